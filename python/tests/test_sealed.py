"""The sealed test split's record (evaluation.sealed): a method meets the test split once; the same files again are
a repeat, other files are refused with the method, the commit and the files named."""

import json

import pytest

from auv_fmu_gym.basics.files import repository_root
from auv_fmu_gym.evaluation import sealed


def policy(tmp_path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_a_method_meets_the_test_split_once(tmp_path):
    ct, vt = policy(tmp_path, "ct.json", "{}"), policy(tmp_path, "vt.json", "[]")
    specs = ["pid", f"pair0={ct}+{vt}"]
    first = sealed.meet(tmp_path, "pairs", specs, "validation split, chosen.json")
    assert set(first["files"]) == {ct, vt} and "repeat_of" not in first
    assert len(first["commit"]) == 40
    again = sealed.meet(tmp_path, "pairs", specs, "validation split, chosen.json")
    assert again["repeat_of"] == first["commit"]
    # another method is its own meeting
    sealed.meet(tmp_path, "ct alone", [f"ct0={ct}"], "validation split")
    ledger = json.loads((tmp_path / sealed.LEDGER).read_text())
    assert [f["method"] for f in ledger["flights"]] == ["pairs", "pairs", "ct alone"]

    # a changed choice is a second look at the test split
    policy(tmp_path, "vt.json", "[1]")
    with pytest.raises(sealed.SealError, match=r"pairs met the test split at commit .*vt\.json"):
        sealed.meet(tmp_path, "pairs", specs, "validation split, chosen.json")
    assert len(json.loads((tmp_path / sealed.LEDGER).read_text())["flights"]) == 3  # nothing recorded


def test_a_meeting_says_how_the_choice_was_made(tmp_path):
    with pytest.raises(sealed.SealError, match="validation split"):
        sealed.meet(tmp_path, "pid", ["pid"], " ")
    assert not (tmp_path / sealed.LEDGER).exists()


def test_the_files_of_controller_specs(tmp_path):
    a, b = policy(tmp_path, "a.json", "{}"), policy(tmp_path, "b.json", "{}")
    assert sealed.files_of(["pid", f"x={a}", f"y=residual:{a}+{b}"]) == [
        tmp_path / "a.json",
        tmp_path / "a.json",
        tmp_path / "b.json",
    ]


EXPERIMENTS = repository_root() / "experiments"


@pytest.mark.parametrize(
    "experiment", sorted(p.parent.name for p in EXPERIMENTS.glob(f"*/{sealed.LEDGER}")) or ["(none found)"]
)
def test_every_experiment_that_flew_the_test_split_records_it(experiment):
    """Each experiment with test figures has its meetings on record, and the files it flew are the files committed
    now: a policy changed without a new meeting (or a restamp) would fail here."""
    ledger = sealed.read(EXPERIMENTS / experiment)
    assert ledger["flights"], experiment
    for flight in ledger["flights"]:
        assert len(flight["commit"]) == 40 and flight["chosen_on"].strip()
        for name, digest in flight["files"].items():
            path = repository_root() / name
            assert sealed.digest(path) == digest, (experiment, name)


def test_the_committed_choices_are_among_the_methods_that_met_the_test_split():
    for experiment in ("outtrack", "metres-pairs"):
        choice = json.loads((EXPERIMENTS / experiment / sealed.CHOICE).read_text())
        met = {name for f in sealed.read(EXPERIMENTS / experiment)["flights"] for name in f["files"]}
        files = choice.get("files", [choice["cross_track"], choice["vertical_track"]])
        assert set(files) <= met, experiment


def test_a_restamp_is_not_a_new_controller_and_any_other_change_is(tmp_path):
    """The digest leaves out the FMU stamp (the GUID and the restamp history) of policies and gains files."""
    from types import SimpleNamespace

    from auv_fmu_gym.export.gains import restamp_gains
    from auv_fmu_gym.export.policy import restamp
    from auv_fmu_gym.fmu import load_model

    real = load_model().description
    other = SimpleNamespace(modelName=real.modelName, guid="{another}", modelVariables=real.modelVariables)
    root = repository_root()
    for name in ("policies/cross_track.json", "policies/pid_tuned.json", "policies/colav_classical.json"):
        document = json.loads((root / name).read_text())
        changed = json.loads(json.dumps(document))
        if "layers" in document:
            after = restamp(document, other, "a test")
            changed["layers"][0]["bias"][0] += 1e-6
        elif "gains" in document:
            after = restamp_gains(document, other, "a test")
            changed["gains"]["autopilot.rudder_kp"] *= 1.0001
        else:
            after = restamp_gains(document, other, "a test", "parameters")
            changed["parameters"]["avoidance.margin"] *= 1.0001
        assert after != document
        files = {}
        for label, content, indent in (("before", document, None), ("after", after, 3), ("changed", changed, None)):
            files[label] = tmp_path / f"{label}.json"
            files[label].write_text(json.dumps(content, indent=indent))
        assert sealed.digest(files["after"]) == sealed.digest(files["before"]), name
        assert sealed.digest(files["changed"]) != sealed.digest(files["before"]), name
