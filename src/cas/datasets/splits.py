"""Train/validation splits, recorded as id lists in the repo so that everyone uses the same programs.

Two kinds, both 80/20 and seeded:
- `train` / `validation`: programs ranked by sha256(seed + key), the first 20% to validation. A hash
  ranking (not `random.shuffle`) so that the split is the same on every machine and Python version.
- `dev` / `train-fit`: the `train` split cut once more, 10% to `dev` by the same hash ranking with its own
  seed. Settings (pipeline options, checkpoints) are chosen on `dev` by a model trained on `train-fit`,
  so that nothing reported on `validation` was looked at while choosing. Derived from the `train` file,
  not recorded separately.
- `train-disjoint` / `validation-disjoint`: whole titles (normalised: lowercased, spaces collapsed) ranked
  the same way and given to validation until it holds 20% of the programs, so no title is in both parts;
  many titles repeat ("Watch TV": 128 programs) and a random split leaks them.

Keys are `<folder>/<file>` (the same in both VirtualHome variants), computed over the `withdoor`
variant, which holds every `morepreconds` program. The files under `data/splits/` are the source of
truth; `tools/make_splits.py` regenerates them and the tests check that it reproduces them.
"""

from __future__ import annotations

import hashlib
from functools import lru_cache
from importlib import resources
from pathlib import Path

from cas.errors import DatasetError

SEED = "cas-splits-v1"
VALIDATION_FRACTION = 0.2
SPLITS = ("train", "validation", "train-disjoint", "validation-disjoint", "dev", "train-fit")
DEV_SEED = "cas-dev-v1"
DEV_FRACTION = 0.1


def _rank(seed: str, key: str) -> str:
    return hashlib.sha256(f"{seed}\0{key}".encode("utf-8")).hexdigest()


def normalize_title(title: str) -> str:
    return " ".join(title.lower().split())


def random_split(keys, fraction: float = VALIDATION_FRACTION, seed: str = SEED) -> tuple[list[str], list[str]]:
    """(train, validation), each sorted."""
    ranked = sorted(set(keys), key=lambda k: _rank(seed, k))
    n_val = round(len(ranked) * fraction)
    return sorted(ranked[n_val:]), sorted(ranked[:n_val])


def title_disjoint_split(key_titles: dict[str, str], fraction: float = VALIDATION_FRACTION,
                         seed: str = SEED) -> tuple[list[str], list[str]]:
    """(train, validation) with no normalised title in both; validation gets whole titles up to `fraction`."""
    by_title: dict[str, list[str]] = {}
    for key, title in key_titles.items():
        by_title.setdefault(normalize_title(title), []).append(key)
    target = round(len(key_titles) * fraction)
    validation: list[str] = []
    for title in sorted(by_title, key=lambda t: _rank(seed, t)):
        if len(validation) >= target:
            break
        if len(validation) + len(by_title[title]) > target + max(1, target // 50):
            continue  # a big title would overshoot: try smaller ones
        validation.extend(by_title[title])
    val = set(validation)
    return sorted(k for k in key_titles if k not in val), sorted(val)


def splits_dir() -> Path:
    return Path(str(resources.files("cas.datasets") / "data" / "splits"))


def split_file(split: str, dataset: str = "virtualhome") -> Path:
    return splits_dir() / f"{dataset}-{split}.txt"


@lru_cache(maxsize=16)
def split_keys(split: str, dataset: str = "virtualhome") -> frozenset[str]:
    """The recorded keys of a split."""
    if split not in SPLITS:
        raise DatasetError(f"unknown split '{split}': use {', '.join(SPLITS)}")
    if split in ("dev", "train-fit"):
        fit, dev = random_split(split_keys("train", dataset), DEV_FRACTION, DEV_SEED)
        return frozenset(dev if split == "dev" else fit)
    path = split_file(split, dataset)
    if not path.exists():
        raise DatasetError(f"no recorded split {path.name}: run tools/make_splits.py")
    return frozenset(line.strip() for line in path.read_text(encoding="utf-8").splitlines()
                     if line.strip() and not line.startswith("#"))


def compute_splits(key_titles: dict[str, str]) -> dict[str, list[str]]:
    train, val = random_split(key_titles)
    train_d, val_d = title_disjoint_split(key_titles)
    return {"train": train, "validation": val, "train-disjoint": train_d, "validation-disjoint": val_d}


def checksum(keys) -> str:
    """sha256 of the sorted keys, one a line: the figure the tests pin."""
    return hashlib.sha256("".join(f"{k}\n" for k in sorted(keys)).encode("utf-8")).hexdigest()
