"""TF-IDF cosine search over short texts: the one implementation that worked-example retrieval and the
retrieval anchor share.

Smoothed idf `log((1 + n) / (1 + df)) + 1`, term counts times idf, l2-normalised, cosine by dot
product; ties go to the earlier document. What a "term" is stays with the caller (word stems and entity
types for examples, plain words for the anchor), and so does what an unseen query term weighs:
`unseen="smooth"` gives it the idf of a term in no document (it then lowers every score alike, so the
ranking is unchanged), `unseen="ignore"` leaves it out.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from typing import Literal

Unseen = Literal["smooth", "ignore"]


class TfIdfIndex:
    def __init__(self, documents: Sequence[Iterable[str]], unseen: Unseen = "ignore"):
        counts = [Counter(doc) for doc in documents]
        df = Counter(term for doc in counts for term in doc)
        n = len(counts)
        self.idf = {term: math.log((1 + n) / (1 + c)) + 1.0 for term, c in df.items()}
        self._unseen_idf = math.log(1 + n) + 1.0 if unseen == "smooth" else 0.0
        self.vectors = [self.vector(doc) for doc in counts]

    def vector(self, terms: Iterable[str]) -> dict[str, float]:
        """The l2-normalised TF-IDF vector of a bag of terms (zero weights left out)."""
        tf = terms if isinstance(terms, Counter) else Counter(terms)
        vec = {t: c * self.idf.get(t, self._unseen_idf) for t, c in tf.items()}
        norm = math.sqrt(sum(v * v for v in vec.values())) or 1.0
        return {t: v / norm for t, v in vec.items() if v}

    def ranked(self, query: Iterable[str]) -> list[tuple[float, int]]:
        """(cosine, document index) for every document, best first, ties by index."""
        q = self.vector(query)
        scores = [(sum(w * doc.get(t, 0.0) for t, w in q.items()), i) for i, doc in enumerate(self.vectors)]
        return sorted(scores, key=lambda x: (-x[0], x[1]))
