"""Splits are recorded, stable (pinned checksums), 80/20, and the disjoint one shares no title."""

import subprocess
import sys
from pathlib import Path

from cas.datasets.registry import load_dataset
from cas.datasets.splits import checksum, normalize_title, random_split, split_keys

ROOT = Path(__file__).resolve().parents[2]
PINNED = {
    "train": "c7ad337f4286f1e9b192ffec706bc7f43baab82dc25fe998e8be2ae3bc1ca9ee",
    "validation": "f0264847ebfac6b7e8e9d8a642f7eed1125d2dc2dc443d5862a9058dbb3c22b0",
    "train-disjoint": "f25326cf7c23c5ee00a11aeb898f8c54a9524af257a3a0147bc6b179201de8ab",
    "validation-disjoint": "fd8277e839291407e6fc6b9240352b16f5e4c41fd0e2676ff4953a73ff563b37",
}


def test_recorded_splits_match_pinned_checksums():
    for split, digest in PINNED.items():
        assert checksum(split_keys(split)) == digest, split


def test_recomputing_reproduces_the_recorded_files():
    run = subprocess.run([sys.executable, str(ROOT / "tools/make_splits.py"), "--check"], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_sizes_and_partition():
    all_keys = {i.meta["key"] for i in load_dataset("virtualhome")}
    for a, b in (("train", "validation"), ("train-disjoint", "validation-disjoint")):
        train, val = split_keys(a), split_keys(b)
        assert not train & val and train | val == all_keys
        assert abs(len(val) / len(all_keys) - 0.2) < 0.01


def test_disjoint_split_shares_no_title():
    train = {normalize_title(i.title) for i in load_dataset("virtualhome", split="train-disjoint")}
    val = {normalize_title(i.title) for i in load_dataset("virtualhome", split="validation-disjoint")}
    assert train and val and not train & val


def test_random_split_leaks_titles_which_is_why_the_disjoint_one_exists():
    train = {normalize_title(i.title) for i in load_dataset("virtualhome", split="train")}
    val = {normalize_title(i.title) for i in load_dataset("virtualhome", split="validation")}
    assert train & val


def test_variants_share_the_split():
    val = load_dataset("virtualhome:morepreconds", split="validation")
    assert val and all(i.meta["key"] in split_keys("validation") for i in val)


def test_hash_split_is_order_independent():
    keys = [f"k{i}" for i in range(100)]
    assert random_split(keys) == random_split(list(reversed(keys)))
    assert len(random_split(keys)[1]) == 20


def test_dev_and_train_fit_partition_the_train_split():
    from cas.datasets.splits import split_keys

    train, dev, fit = split_keys("train"), split_keys("dev"), split_keys("train-fit")
    assert dev | fit == train and not dev & fit
    assert abs(len(dev) - round(len(train) * 0.1)) <= 1
    assert not dev & split_keys("validation")
