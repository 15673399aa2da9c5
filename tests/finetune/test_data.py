"""Training examples: the fine-tuned-mode prompt, a target the post-processing reads back, the loss mask."""

import json

import pytest

from cas.actions import Action, parse_sequence
from cas.errors import DatasetError
from cas.finetune.data import ProgramPair, Tokenized, build_examples, collate, load_pairs, program_entities, target_text, tokenize_examples


def test_pairs_from_jsonl_by_split(fixture_path):
    train = load_pairs(fixture_path, "train")
    val = load_pairs(fixture_path, "validation")
    assert len(train) == 16 and len(val) == 8
    assert not {p.id for p in train} & {p.id for p in val}
    assert all(isinstance(a, Action) for a in train[0].actions)


def test_bad_dataset_files(tmp_path):
    with pytest.raises(DatasetError, match="not found"):
        load_pairs(str(tmp_path / "missing.jsonl"), "train")
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps({"id": "x", "command": "go"}) + "\n")
    with pytest.raises(DatasetError, match="bad.jsonl:1"):
        load_pairs(str(bad), "train")
    empty = tmp_path / "empty.jsonl"
    empty.write_text(json.dumps({"id": "x", "command": "go", "program": ["walk(kitchen)"], "split": "validation"}) + "\n")
    with pytest.raises(DatasetError, match="no record in split 'train'"):
        load_pairs(str(empty), "train")
    no_program = tmp_path / "no_program.jsonl"
    no_program.write_text(json.dumps({"format": "cas-items/1", "id": "x", "domain": "home", "commands": ["go"],
                                      "reference": []}) + "\n")
    with pytest.raises(DatasetError, match="no description/program pairs"):
        load_pairs(str(no_program), "train")


def test_prompt_is_the_finetuned_translation_prompt(fixture_path):
    from cas.domain.load import load_domain
    from cas.pipeline.translate import translation_prompt

    pair = load_pairs(fixture_path, "train")[1]
    ex = build_examples([pair])[0]
    domain = load_domain("virtualhome")
    assert ex.prompt == translation_prompt(domain, pair.command, program_entities(pair.actions), mode="finetuned")
    assert pair.command in ex.prompt
    assert "walk(" not in ex.prompt  # fine-tuned mode lists no actions
    assert program_entities(pair.actions) == sorted(set(program_entities(pair.actions)))


def test_target_round_trips_through_post_processing(fixture_path):
    from cas.domain.load import load_domain
    from cas.pipeline.parse import parse_output
    from cas.pipeline.postprocess import ground

    domain = load_domain("virtualhome")
    for pair in load_pairs(fixture_path, "train"):
        text = target_text(pair.actions)
        assert text.endswith("\n\n")  # the pipeline's stop sequence, and the grammar's terminator
        actions, removed = ground(domain, parse_output(text))
        expected = [a for i, a in enumerate(pair.actions) if i == 0 or a != pair.actions[i - 1]]  # repeats are removed
        assert actions == expected, removed


def test_registered_virtualhome_pairs_when_available():
    pytest.importorskip("cas.datasets.registry")
    pairs = load_pairs("virtualhome", "validation")
    assert len(pairs) > 100
    assert all(p.command and p.actions and p.domain == "virtualhome" for p in pairs[:50])


def test_collate_pads_left_and_counts_targets():
    batch = [Tokenized("a", [1, 2, 3, 4], [-100, -100, 3, 4]), Tokenized("b", [5, 6], [-100, 6])]
    out = collate(batch, pad_id=0)
    assert out["input_ids"].tolist() == [[1, 2, 3, 4], [0, 0, 5, 6]]
    assert out["attention_mask"].tolist() == [[1, 1, 1, 1], [0, 0, 1, 1]]
    assert out["position_ids"].tolist()[1][2:] == [0, 1]
    assert out["labels"].tolist()[1] == [-100, -100, -100, 6]
    assert out["keep"] == 3  # logits for the longest target (2 tokens) plus the position before it


class _Tok:
    """A character-level stand-in for a tokenizer with a ChatML template (shape of SmolLM2's)."""

    chat_template = "chatml"
    eos_token = "<e>"

    def apply_chat_template(self, messages, tokenize=False, add_generation_prompt=False):
        text = "".join(f"<{m['role']}>{m['content']}<e>\n" for m in messages)
        return text + ("<assistant>" if add_generation_prompt else "")

    def __call__(self, text, add_special_tokens=False):
        return {"input_ids": [ord(c) for c in text]}


def test_loss_covers_the_reply_only():
    ex = build_examples([ProgramPair("1", "go to the kitchen", (Action("walk", ("kitchen",)),))])[0]
    (tok,), dropped = tokenize_examples(_Tok(), [ex], chat=True, max_length=10_000)
    reply = "".join(chr(i) for i, label in zip(tok.input_ids, tok.labels) if label != -100)
    assert reply == "walk(kitchen)\n\n<e>\n"
    prompt = "".join(chr(i) for i, label in zip(tok.input_ids, tok.labels) if label == -100)
    assert prompt.startswith("<user>") and prompt.endswith("<assistant>") and "go to the kitchen" in prompt
    assert dropped == 0
    kept, dropped = tokenize_examples(_Tok(), [ex], chat=True, max_length=20)
    assert kept == [] and dropped == 1


def test_edit_prompt_shows_the_nearest_other_program_never_the_item_itself(fixture_path):
    from cas.domain.load import load_domain
    from cas.finetune.data import command_entities
    from cas.pipeline.translate import translation_prompt

    train = load_pairs(fixture_path, "train")
    examples = build_examples(train, "edit")
    domain = load_domain("virtualhome")
    for pair, ex in zip(train, examples):
        shown = ex.prompt.split("The entities in the environment")[0]
        assert f'Task: "{pair.command}"' not in shown  # the pair is never its own neighbour
        assert ex.prompt.startswith('Task: "') and ex.prompt.rstrip().endswith(f'"{pair.command}"')
        assert "The actions available" not in ex.prompt
        assert ex.target == target_text(pair.actions)
    # exactly the prompt the pipeline builds in edit mode, with the command's entities (no oracle list)
    first = examples[0]
    entities = command_entities(domain, train[0].command)
    assert first.prompt.endswith(translation_prompt(domain, train[0].command, entities, mode="edit")
                                 .split("The entities in the environment")[1])


def test_edit_prompt_for_validation_draws_neighbours_from_the_training_pool(fixture_path):
    train = load_pairs(fixture_path, "train")
    val = load_pairs(fixture_path, "validation")
    commands = {p.command for p in train}
    for ex in build_examples(val, "edit", pool=train):
        neighbour = ex.prompt.split('"')[1]
        assert neighbour in commands


def test_neighbour_ranks_train_each_pair_with_each_of_its_nearest_as_the_pipelines_edits_show_them(fixture_path):
    from cas.domain.load import load_domain
    from cas.domain.model import Example
    from cas.pipeline.examples import select_examples

    train = load_pairs(fixture_path, "train")
    ranked = build_examples(train, "edit", ranks=3, similarity="words")
    single = build_examples(train, "edit", similarity="words")
    by_id = {ex.id: ex for ex in ranked}
    assert [ex for ex in ranked if "@" not in ex.id] == single  # rank 1 is the plain edit example
    domain = load_domain("virtualhome")
    pair = train[0]
    pool = [Example(p.command, p.actions) for p in train if p is not pair]
    # the pipeline's edits of this command (nearest last) from the pool without the item itself
    nearest = select_examples(domain, pair.command, 3, pool, "words")
    for rank, example in zip((1, 2, 3), reversed(nearest)):
        ex = by_id[pair.id if rank == 1 else f"{pair.id}@{rank}"]
        assert ex.prompt.startswith(f'Task: "{example.command}"')
        assert ex.target == target_text(pair.actions)
    assert len({by_id[i].prompt for i in (pair.id, f"{pair.id}@2", f"{pair.id}@3")}) == 3


def test_neighbour_ranks_must_be_at_least_one():
    from cas.errors import BadInputError
    from cas.finetune.presets import TrainConfig

    with pytest.raises(BadInputError, match="neighbour_ranks"):
        TrainConfig(neighbour_ranks=0)
    with pytest.raises(BadInputError, match="similarity"):
        TrainConfig(similarity="cosine")


def test_unknown_training_prompt_is_a_clear_error(fixture_path):
    from cas.errors import BadInputError

    with pytest.raises(BadInputError, match="unknown training prompt"):
        build_examples(load_pairs(fixture_path, "train"), "oracle")


def test_a_dataset_list_concatenates_and_a_pool_without_splits_only_trains():
    from cas.datasets.registry import load_dataset
    from cas.finetune.data import load_training_pairs

    mapped = load_pairs("virtualhome-home", "train")
    pool = load_dataset("home-examples")
    train = load_training_pairs("virtualhome-home,home-examples", "train", training=True)
    assert len(train) == len(mapped) + len(pool)
    assert [p.command for p in train[len(mapped):]] == [i.commands[0] for i in pool]
    validation = load_training_pairs("virtualhome-home,home-examples", "validation", training=False)
    assert validation == load_pairs("virtualhome-home", "validation")  # the pool is training data only
    with pytest.raises(DatasetError, match="bad dataset list"):
        load_training_pairs("virtualhome-home,,home-examples", "train", training=True)


def _pair(i: int, command: str, program: list[str]) -> ProgramPair:
    return ProgramPair(f"p{i}", command, tuple(parse_sequence(" ".join(program))), "virtualhome")


def test_near_program_is_the_nearest_other_program_within_half_the_targets_length():
    from cas.finetune.data import near_program

    target = _pair(0, "watch tv", ["walk(living_room)", "switch_on(television)", "sit(sofa)", "look_at(television)"])
    one_off = _pair(1, "relax", ["walk(living_room)", "switch_on(television)", "sit(sofa)"])
    same = _pair(2, "see the news", ["walk(living_room)", "switch_on(television)", "sit(sofa)", "look_at(television)"])
    far = _pair(3, "make coffee", ["walk(kitchen)", "switch_on(coffe_maker)", "grab(cup)"])
    assert near_program(target, [target, far, one_off, same]) is same  # the item itself is left out
    assert near_program(target, [target, far, one_off]) is one_off
    assert near_program(target, [target, far]) is None  # 4 edits away from a 4-step program: nothing fits
    short = _pair(4, "sit", ["sit(sofa)"])
    assert near_program(short, [short, _pair(5, "rest", ["sit(chair)"])]) is None  # half of 1 step: only a copy


def test_copy_neighbours_add_one_example_showing_the_nearest_program(fixture_path):
    from cas.finetune.data import near_program

    train = load_pairs(fixture_path, "train")
    plain = build_examples(train, "edit")
    copies = build_examples(train, "edit", copy_neighbours=True)
    assert [ex for ex in copies if not ex.id.endswith("@copy")] == plain
    added = {ex.id: ex for ex in copies if ex.id.endswith("@copy")}
    expected = {p.id: near_program(p, train) for p in train}
    assert set(added) == {f"{i}@copy" for i, near in expected.items() if near is not None}
    assert added  # the fixture has programs near each other
    for pair_id, ex in added.items():
        near = expected[pair_id.removesuffix("@copy")]
        assert ex.prompt.startswith(f'Task: "{near.command}"\n' + target_text(near.actions).rstrip("\n"))
        assert ex.target == target_text(next(p for p in train if p.id == ex.id.removesuffix("@copy")).actions)


def test_the_training_pool_spec_names_the_pairs_an_edit_adapter_was_trained_on(fixture_path):
    from cas.datasets.pools import example_pool
    from cas.finetune.data import load_training_pairs, training_pool_spec

    for datasets, split in ((fixture_path, "train"), ("virtualhome-home,home-examples", "train")):
        spec = training_pool_spec(datasets, split)
        trained = load_training_pairs(datasets, split, training=True)
        assert [ex.command for ex in example_pool(spec)] == [p.command for p in trained]
    assert training_pool_spec("virtualhome-home,home-examples", "train") == "virtualhome-home@train,home-examples"
