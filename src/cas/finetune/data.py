"""Training examples: the paper's command-translation prompt in fine-tuned mode, and the program as target.

Each example is one description/program pair. The prompt is exactly what the pipeline sends in fine-tuned
mode (`translation_prompt(..., mode="finetuned")`: the task, the program's objects as the entities, no
action list), passed through the model's chat template with the same function the hf backend uses at
inference (`cas.llm.hf.chat_text`), so training and inference cannot drift. The target is the program in
the canonical predicate form, one action a line, ended by a blank line (`walk(kitchen)\\ngrab(cup)\\n\\n`):
it is what `cas.pipeline.parse` reads without guessing, what the domain grammar of constrained decoding
admits, and it stops at the pipeline's `\\n\\n` stop sequence. The loss covers the target tokens only.

Data comes from the dataset registry (`cas.datasets.registry.load_dataset(name, split=...)`): a
registered dataset, or a JSONL file of `cas-items/1` records (`cas.datasets.jsonl`, what `cas data
export` writes, the editor's corrections included). A record's commands joined are the description.
"""

from __future__ import annotations

from dataclasses import dataclass

from cas.actions import Action, format_sequence, levenshtein
from cas.domain.model import Domain
from cas.errors import BadInputError, CasError, DatasetError


@dataclass(frozen=True)
class ProgramPair:
    """A description and the program humans wrote for it."""

    id: str
    command: str
    actions: tuple[Action, ...]
    domain: str = "virtualhome"


@dataclass(frozen=True)
class TrainingExample:
    id: str
    prompt: str  # the translation prompt, before any chat template
    target: str  # the program text the model must produce


def program_entities(actions: tuple[Action, ...] | list[Action]) -> list[str]:
    """The objects a program names, sorted (the order must not leak the program's order)."""
    return sorted({arg for action in actions for arg in action.args})


def target_text(actions: tuple[Action, ...] | list[Action]) -> str:
    return format_sequence(list(actions)) + "\n\n"


def _from_item(item) -> ProgramPair:
    """A `cas.datasets` DatasetItem (id, title, commands, reference, domain) as a pair."""
    commands = [c for c in item.commands if c and c.strip()]
    command = " ".join(c.strip() for c in commands) or item.title
    return ProgramPair(item.id, command, tuple(item.reference), item.domain)


def load_pairs(dataset: str, split: str, required: bool = True) -> list[ProgramPair]:
    """The description/program pairs of one split of a registered dataset or a `cas-items/1` JSONL file
    (its records' `split` fields; a record without one is training data). `required=False` gives [] for
    a file with no record in the split (a user's corrections need not set validation data aside)."""
    from cas.datasets.jsonl import is_items_file, split_of
    from cas.datasets.registry import load_dataset

    if not required and is_items_file(dataset) and all(split_of(i) != split for i in load_dataset(dataset)):
        return []
    try:
        items = load_dataset(dataset, split=split or None)
    except CasError:
        raise
    except Exception as exc:
        raise DatasetError(f"could not load dataset '{dataset}' split '{split}': {exc}") from exc
    pairs = [p for p in map(_from_item, items) if p.command and p.actions]
    if not pairs:
        raise DatasetError(f"dataset '{dataset}' split '{split}' has no description/program pairs")
    return pairs


def training_pairs(config) -> tuple[list[ProgramPair], list[ProgramPair]]:
    """(training pairs, validation pairs) of a `TrainConfig`, cut to its `max_*_examples`; a file need
    not hold validation records (then there are none, and no validation loss)."""
    train = load_training_pairs(config.dataset, config.train_split, training=True)
    val = load_training_pairs(config.dataset, config.validation_split, training=False, required=False) \
        if config.validation_split else []
    return train[: config.max_train_examples or None], val[: config.max_validation_examples or None]


def dataset_identity(dataset: str) -> dict:
    """`{"dataset_sha256": ...}` for a JSONL file (a user's corrections change from run to run, so the
    manifest says which version an adapter was trained on); nothing for a registered dataset."""
    from cas.datasets.jsonl import is_items_file
    from cas.files import hash_file, user_path

    files = [name.strip() for name in dataset.split(",") if is_items_file(name.strip())]
    if not files:
        return {}
    if len(files) == 1 and files[0] == dataset.strip():
        return {"dataset_sha256": hash_file(user_path(dataset))}
    return {"dataset_sha256": {name: hash_file(user_path(name)) for name in files}}


def data_summary(config) -> dict:
    """What a run would train on, for the dry run: the counts and the first training example as the
    model would see it (so a user can check that their records are read as they meant)."""
    train, val = training_pairs(config)
    first = build_examples(train[:1], config.prompt, pool=train, neighbours=config.neighbours,
                           similarity=config.similarity)[0]
    return {"dataset": config.dataset, **dataset_identity(config.dataset), "train_pairs": len(train),
            "validation_pairs": len(val),
            "first_example": {"id": first.id, "prompt": first.prompt, "target": first.target}}


PROMPTS = ("finetuned", "edit")


def _split_by_split(name: str) -> bool:
    """Whether a dataset is read one split at a time (a JSONL file, or a registered dataset with splits);
    one without splits (a pool such as `home-examples`) is training data as a whole."""
    from cas.datasets.jsonl import is_items_file
    from cas.datasets.registry import has_splits

    return is_items_file(name) or has_splits(name)


def load_training_pairs(datasets: str, split: str, training: bool, required: bool = True) -> list[ProgramPair]:
    """The pairs of one split of each dataset in a comma-separated list (`virtualhome-home,home-examples`),
    concatenated in order. A registered dataset without splits (a pool such as the maintainer-written
    `home-examples`) is training data only: all of it for the training split, none for validation.
    `required=False`: no pairs at all is an empty list, not an error (see `load_pairs`)."""
    out: list[ProgramPair] = []
    for name in (n.strip() for n in datasets.split(",")):
        if not name:
            raise DatasetError(f"bad dataset list '{datasets}': use NAME[,NAME...]")
        if _split_by_split(name):
            out += load_pairs(name, split, required=training and required)
        elif training:
            out += load_pairs(name, "")
    if not out and required:
        raise DatasetError(f"datasets '{datasets}' split '{split}' have no description/program pairs")
    return out


def training_pool_spec(datasets: str, split: str) -> str:
    """The example-pool spec (cas.datasets.pools) of what `load_training_pairs` trains on: `NAME@SPLIT`
    for a dataset with splits, the whole of one without (`virtualhome-home@train,home-examples`), so an
    edit adapter can be shown neighbours from the very pairs it was trained on."""
    names = [n.strip() for n in datasets.split(",")]
    return ",".join(f"{n}@{split}" if split and _split_by_split(n) else n for n in names)


def build_examples(pairs: list[ProgramPair], prompt: str = "finetuned",
                   pool: list[ProgramPair] | None = None, neighbours: int = 1, ranks: int = 1,
                   similarity: str = "stems", copy_neighbours: bool = False) -> list[TrainingExample]:
    """The training prompt of each pair, exactly as the pipeline builds it at inference.

    - `finetuned` (the paper's): the task and the program's objects (sorted), no action list.
    - `edit`: the `neighbours` pairs of `pool` (default: `pairs` itself) nearest to the command, by the
      pipeline's own example retrieval, with the pair itself left out; and the entities the command
      names, as the pipeline resolves them. The model learns to copy and edit the nearest program, and
      sees at training what it will see at inference (no oracle entity list). `ranks` > 1: each pair once
      per rank r (ids `ID`, `ID@2`, ...), showing the `neighbours` nearest from the r-th on, as the
      pipeline's r-th edit does; `similarity` is the retrieval's (cas.pipeline.examples).
      `copy_neighbours`: each pair also once (id `ID@copy`) with the pool program nearest to its own
      program shown as the nearest neighbour, when it is at most half the target's length of edits away
      (`near_program`). Retrieval by command rarely shows a program that already fits, so a model
      trained on it alone learns to change what it is shown; these examples teach it to keep what fits.
    """
    from cas.domain.load import load_domain
    from cas.domain.model import Example
    from cas.pipeline.examples import ExampleIndex
    from cas.pipeline.translate import translation_prompt

    if prompt not in PROMPTS:
        raise BadInputError(f"unknown training prompt '{prompt}': use {' or '.join(PROMPTS)}")
    domains: dict[str, Domain] = {}
    indexes: dict[str, tuple[ExampleIndex, dict[int, Example], list[ProgramPair]]] = {}
    source = pairs if pool is None else pool
    out = []
    for pair in pairs:
        if pair.domain not in domains:
            try:
                domains[pair.domain] = load_domain(pair.domain)
            except CasError:
                domains[pair.domain] = load_domain("home")  # fine-tuned mode does not list actions
        domain = domains[pair.domain]
        if prompt == "finetuned":
            text = translation_prompt(domain, pair.command, program_entities(pair.actions), mode="finetuned")
            out.append(TrainingExample(pair.id, text, target_text(pair.actions)))
        else:
            if pair.domain not in indexes:
                own = [p for p in source if p.domain == pair.domain]
                examples = {id(p): Example(p.command, p.actions) for p in own}
                indexes[pair.domain] = (ExampleIndex(domain, list(examples.values()), similarity), examples, own)
            index, by_pair, own_pairs = indexes[pair.domain]
            entities = command_entities(domain, pair.command)
            for rank in range(1, ranks + 1):
                # nearest() puts the nearest last, so the first `neighbours` of the k are those from the rank-th on
                shown = index.nearest(pair.command, neighbours + rank - 1, skip=by_pair.get(id(pair)))[:neighbours]
                if rank > 1 and len(shown) < neighbours:
                    break  # the pool has no neighbour this far out
                if rank == 1:
                    by_command = shown  # the copy example keeps these beside the program it shows
                text = translation_prompt(domain, pair.command, entities, mode="edit", examples=shown)
                out.append(TrainingExample(pair.id if rank == 1 else f"{pair.id}@{rank}", text,
                                           target_text(pair.actions)))
            near = near_program(pair, own_pairs) if copy_neighbours else None
            if near is not None:
                shown = [e for e in by_command if e.actions != near.actions][-(neighbours - 1):] if neighbours > 1 else []
                text = translation_prompt(domain, pair.command, entities, mode="edit",
                                          examples=shown + [by_pair[id(near)]])
                out.append(TrainingExample(f"{pair.id}@copy", text, target_text(pair.actions)))
    return out


def near_program(pair: ProgramPair, pool: list[ProgramPair]) -> ProgramPair | None:
    """The pair of `pool` (the pair itself left out) whose program is nearest to `pair`'s, by Levenshtein
    distance over whole actions, if at most half the target's length away (ties: the first); else None."""
    bound = len(pair.actions) // 2
    best, best_distance = None, bound + 1
    for other in pool:
        if other is pair or other.domain != pair.domain or abs(len(other.actions) - len(pair.actions)) >= best_distance:
            continue
        distance = levenshtein(pair.actions, other.actions)
        if distance < best_distance:
            best, best_distance = other, distance
    return best


def command_entities(domain, command: str) -> list[str]:
    """The entities a command names, first mention first, each once (what `entities="command"` gives)."""
    from cas.pipeline.resolve import resolver_for

    seen: dict[str, None] = {}
    for mention in resolver_for(domain).mentions(command):
        seen.setdefault(mention.entity, None)
    return list(seen)


@dataclass
class Tokenized:
    id: str
    input_ids: list[int]
    labels: list[int]  # -100 on the prompt: the loss covers the target only


def _assistant_suffix(tokenizer, prompt_text: str, user_prompt: str, target: str) -> str | None:
    """The target as the chat template closes an assistant turn (`...<|im_end|>`), or None when the
    template does not render the conversation as prompt + reply."""
    full = tokenizer.apply_chat_template([{"role": "user", "content": user_prompt},
                                          {"role": "assistant", "content": target}], tokenize=False)
    if not full.startswith(prompt_text):
        return None
    return full[len(prompt_text):]


def tokenize_examples(tokenizer, examples: list[TrainingExample], chat: bool = True,
                      max_length: int = 384) -> tuple[list[Tokenized], int]:
    """Token ids and labels of each example; examples longer than `max_length` are dropped (a cut
    program would teach the model to stop mid-task). Returns (tokenized, number dropped)."""
    from cas.llm.hf import chat_text

    use_template = chat and bool(getattr(tokenizer, "chat_template", None))
    eos = tokenizer.eos_token or ""
    out, dropped = [], 0
    for ex in examples:
        prompt_text = chat_text(tokenizer, ex.prompt, chat)
        if use_template:
            suffix = _assistant_suffix(tokenizer, prompt_text, ex.prompt, ex.target.rstrip("\n"))
            # The template strips nothing we need, but keep the blank line the pipeline stops on.
            reply = ex.target + suffix[len(ex.target.rstrip("\n")):].lstrip("\n") if suffix is not None and \
                suffix.startswith(ex.target.rstrip("\n")) else ex.target + eos
            prompt_ids = tokenizer(prompt_text, add_special_tokens=False)["input_ids"]
        else:
            reply = ex.target + eos
            prompt_ids = tokenizer(prompt_text, add_special_tokens=True)["input_ids"]
        target_ids = tokenizer(reply, add_special_tokens=False)["input_ids"]
        ids = list(prompt_ids) + list(target_ids)
        if len(ids) > max_length:
            dropped += 1
            continue
        out.append(Tokenized(ex.id, ids, [-100] * len(prompt_ids) + list(target_ids)))
    return out, dropped


def collate(batch: list[Tokenized], pad_id: int):
    """Tensors padded on the left to the batch's longest example (not to a fixed length, which measured 3x
    slower on a CPU). Left padding puts every target at the end, so the loss needs logits for the last
    `keep` positions only (`cas.finetune.train.batch_loss`); position ids count real tokens only, as at
    inference."""
    import torch

    width = max(len(t.input_ids) for t in batch)
    ids = torch.full((len(batch), width), pad_id, dtype=torch.long)
    labels = torch.full((len(batch), width), -100, dtype=torch.long)
    mask = torch.zeros((len(batch), width), dtype=torch.long)
    for i, t in enumerate(batch):
        n = len(t.input_ids)
        ids[i, width - n:] = torch.tensor(t.input_ids)
        labels[i, width - n:] = torch.tensor(t.labels)
        mask[i, width - n:] = 1
    positions = (mask.cumsum(-1) - 1).clamp(min=0)
    keep = 1 + max(sum(1 for label in t.labels if label != -100) for t in batch)
    return {"input_ids": ids, "attention_mask": mask, "position_ids": positions, "labels": labels, "keep": keep}
