"""ONNX export: onnxruntime's output equals SB3's deterministic predict (times scale) and NumpyPolicy on the JSON of
the same export; the graph is valid ONNX of the stated opset; the metadata names the variables and the FMU; the CLI
writes it and refuses a bad --format."""

import copy
import hashlib
import json
from contextlib import contextmanager

import numpy as np
import onnx
import onnxruntime as ort
import pytest
import torch
from test_training import TINY

from auv_fmu_gym.cli import main
from auv_fmu_gym.export.onnx_export import IR_VERSION, OPSET, PRECISIONS, metadata_of, to_onnx
from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.training.sb3 import export_policy, load_run


def _session(model: onnx.ModelProto) -> ort.InferenceSession:
    options = ort.SessionOptions()
    options.intra_op_num_threads = options.inter_op_num_threads = 1
    return ort.InferenceSession(model.SerializeToString(), options, providers=["CPUExecutionProvider"])


def _run(model: onnx.ModelProto, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    fmu_inputs, action = _session(model).run(["fmu_inputs", "action"], {"obs": obs})
    return fmu_inputs, action


def _observations(n: int, dim: int, seed: int) -> np.ndarray:
    """In the observation box [-1, 1], then outside it (some far enough to hit the normalization's clip at 10)."""
    rng = np.random.default_rng(seed)
    parts = [rng.uniform(-1, 1, (n, dim)), rng.normal(0, 5, (n // 4, dim)), rng.normal(0, 100, (n // 4, dim))]
    return np.concatenate(parts).astype(np.float32)


def _sb3_inputs(sb3, vec_normalize, document, obs):
    """SB3's deterministic predict, through the run's VecNormalize, in the FMU's units."""
    action, _ = sb3.predict(obs if vec_normalize is None else vec_normalize.normalize_obs(obs), deterministic=True)
    scale = np.array(document["action"]["scale"])
    return action * scale + np.array(document["action"].get("offset", 0.0))


@contextmanager
def _shifted(sb3, obs: np.ndarray | None, side: str | None):
    """The action head's bias shifted so that a third of the Gaussian means of `obs` (as the network sees them) lie
    past the `side` bound of every action: the clip is exercised without amplifying the float32 rounding of SB3's
    network (a larger gain would). `side` None: the model as it is."""
    bias = sb3.policy.action_net.bias
    saved = bias.detach().clone()
    if side is not None:
        with torch.no_grad():
            mean = sb3.policy.get_distribution(torch.as_tensor(obs)).distribution.mean.numpy().astype(np.float64)
            if side == "high":
                shift = sb3.action_space.high - np.quantile(mean, 2 / 3, axis=0)
            else:
                shift = sb3.action_space.low - np.quantile(mean, 1 / 3, axis=0)
            bias.add_(torch.as_tensor(shift, dtype=torch.float32))
    try:
        yield
    finally:
        with torch.no_grad():
            bias.copy_(saved)


def _compare(sb3, vec_normalize, agent, description, obs):
    """Export `sb3`, build its ONNX model in both precisions and hold them to SB3's predict (1e-6) and NumpyPolicy
    (1e-12 in float64, 1e-6 in float32); the document and SB3's FMU inputs."""
    document = export_policy(sb3, agent, description, vec_normalize)
    expected = _sb3_inputs(sb3, vec_normalize, document, obs)
    policy = NumpyPolicy(document)
    for precision in PRECISIONS:
        fmu_inputs, action = _run(to_onnx(document, precision), obs)
        tolerance = 1e-12 if precision == "float64" else 1e-6
        np.testing.assert_allclose(fmu_inputs, expected, rtol=0, atol=1e-6, err_msg=precision)
        np.testing.assert_allclose(fmu_inputs, policy.inputs(obs), rtol=0, atol=tolerance, err_msg=precision)
        np.testing.assert_allclose(action, policy.action(obs), rtol=0, atol=tolerance, err_msg=precision)
    return document, expected


def _check_clipped(document, expected, side):
    """About a third of the inputs of every action at the `side` bound (times scale), none past it."""
    action = document["action"]
    bound = np.array(action[side]) * np.array(action["scale"]) + np.array(action.get("offset", 0.0))
    share = np.isclose(expected, bound, rtol=0, atol=1e-12).mean(axis=0)
    assert ((share > 0.25) & (share < 0.45)).all(), share
    assert (expected <= bound + 1e-12).all() if side == "high" else (expected >= bound - 1e-12).all()


@pytest.fixture(scope="module")
def ct_run(tmp_path_factory, fmu_path):
    """A short PPO run of the cross-track agent (VecNormalize of observations) through `auv-fmu-gym train`."""
    folder = tmp_path_factory.mktemp("onnx-run")
    config = folder / "tiny.toml"
    config.write_text(TINY)
    argv = ["--fmu", fmu_path, "train", "ct", "--preset", "tiny", "--config", str(config)]
    assert main([*argv, "--timesteps", "256", "--out", str(folder / "ct"), "--no-progress"]) == 0
    return folder / "ct"


@pytest.fixture(scope="module")
def e2e(tiny_e2e_model, model):
    """An end-to-end (PathFollowing) PPO model without VecNormalize, and its document."""
    sb3 = tiny_e2e_model
    return sb3, export_policy(sb3, "PathFollowing", model.description, metadata={"note": "test"})


def test_cli_writes_json_and_onnx_of_one_document(ct_run, tmp_path, fmu_path, model, capsys):
    out = tmp_path / "policy" / "ct"
    assert main(["--fmu", fmu_path, "export", str(ct_run), str(out), "--format", "both"]) == 0
    assert "ct.json and" in capsys.readouterr().out
    document = json.loads((tmp_path / "policy" / "ct.json").read_text())
    onnx_model = onnx.load(str(tmp_path / "policy" / "ct.onnx"))
    onnx.checker.check_model(onnx_model, full_check=True)
    meta = metadata_of(onnx_model)
    assert meta["document_sha256"] == hashlib.sha256((tmp_path / "policy" / "ct.json").read_bytes()).hexdigest()
    assert json.loads(meta["metadata"]) == document["metadata"]
    assert json.loads(meta["metadata"])["export_provenance"]["fmu"]["guid"] == model.description.guid

    sb3, vec_normalize = load_run(ct_run, "best")
    obs = _observations(4000, 16, 0)
    assert np.abs(vec_normalize.normalize_obs(obs)).max() == vec_normalize.clip_obs, "the normalization clips"
    fmu_inputs, action = _run(onnx_model, obs)
    expected = _sb3_inputs(sb3, vec_normalize, document, obs)
    np.testing.assert_allclose(fmu_inputs, expected, rtol=0, atol=1e-6)
    assert np.abs(expected).max() > 0, "not a degenerate all-zero policy"
    policy = NumpyPolicy(document)
    np.testing.assert_allclose(fmu_inputs, policy.inputs(obs), rtol=0, atol=1e-12)
    np.testing.assert_allclose(action, policy.action(obs), rtol=0, atol=1e-12)

    # --format onnx writes OUT itself; the default is the JSON file.
    assert main(["--fmu", fmu_path, "export", str(ct_run), str(tmp_path / "only.onnx"), "--format", "onnx"]) == 0
    np.testing.assert_array_equal(_run(onnx.load(str(tmp_path / "only.onnx")), obs)[0], fmu_inputs)
    assert main(["--fmu", fmu_path, "export", str(ct_run), str(tmp_path / "default")]) == 0
    assert json.loads((tmp_path / "default").read_text())["format"] == "auv-fmu-policy"


def test_normalized_cross_track_matches_predict_in_and_out_of_the_bounds(ct_run, model):
    """The run's model, and with its head shifted so that the action clip works at either bound."""
    sb3, vec_normalize = load_run(ct_run, "best")
    obs = _observations(4000, 16, 1)
    for side in (None, "low", "high"):
        with _shifted(sb3, vec_normalize.normalize_obs(obs), side):
            document, expected = _compare(sb3, vec_normalize, "CrossTrack", model.description, obs)
        if side is not None:
            _check_clipped(document, expected, side)
    assert document["observation"]["normalization"] is not None


def test_end_to_end_without_normalization(e2e, model):
    sb3, document = e2e
    assert document["observation"]["normalization"] is None
    onnx_model = to_onnx(document)
    assert not any(n.op_type == "Clip" for n in onnx_model.graph.node), "no normalization in the graph"
    obs = _observations(4000, 11, 2)
    for side in (None, "low", "high"):
        with _shifted(sb3, obs, side):
            document, expected = _compare(sb3, None, "PathFollowing", model.description, obs)
        if side is not None:
            _check_clipped(document, expected, side)
    fmu_inputs, _ = _run(onnx_model, obs)
    one, _ = _run(onnx_model, obs[:1])
    np.testing.assert_array_equal(one, fmu_inputs[:1])


def test_the_graph_opset_dtypes_and_metadata(e2e, model):
    _, document = e2e
    onnx_model = to_onnx(document)
    onnx.checker.check_model(onnx_model, full_check=True)
    assert [(o.domain, o.version) for o in onnx_model.opset_import] == [("", OPSET)] and OPSET == 17
    assert onnx_model.ir_version == IR_VERSION == 8
    graph = onnx_model.graph
    shape = [[d.dim_param or d.dim_value for d in v.type.tensor_type.shape.dim] for v in (*graph.input, *graph.output)]
    dtypes = [v.type.tensor_type.elem_type for v in (*graph.input, *graph.output)]
    assert [v.name for v in graph.input] == ["obs"] and [v.name for v in graph.output] == ["fmu_inputs", "action"]
    assert shape == [["batch", 11], ["batch", 3], ["batch", 3]]
    assert dtypes == [onnx.TensorProto.FLOAT, onnx.TensorProto.DOUBLE, onnx.TensorProto.DOUBLE]
    meta = metadata_of(onnx_model)
    assert json.loads(meta["observation.variables"]) == model.names("obs_e2e")
    assert json.loads(meta["action.variables"]) == ["n", "delta_r", "delta_s"]
    assert json.loads(meta["action.units"]) == ["1", "rad", "rad"]
    assert meta["fmu.guid"] == model.description.guid and meta["agent"] == "PathFollowing"
    assert json.loads(meta["autopilots"]) == document["autopilots"]
    assert json.loads(meta["metadata"]) == {"note": "test"} and meta["observation.normalized"] == "false"
    assert meta["format"] == "auv-fmu-policy" and meta["format_version"] == str(document["version"])


def test_offset_and_other_activations(ct_run, model):
    """`action.offset` (a coming format version's term) is added when present; relu, elu, leaky_relu as numpy."""
    sb3, vec_normalize = load_run(ct_run, "best")
    document = export_policy(sb3, "CrossTrack", model.description, vec_normalize)
    obs = _observations(2000, 16, 3)
    expected = NumpyPolicy(document).inputs(obs)
    for offset in (None, [0.0], [0.125]):
        with_offset = copy.deepcopy(document)
        with_offset["action"].pop("offset", None)
        if offset is not None:
            with_offset["action"]["offset"] = offset
        onnx_model = to_onnx(with_offset)
        added = any(n.op_type == "Add" and n.output[0] == "fmu_inputs" for n in onnx_model.graph.node)
        assert added == (offset == [0.125]), "a node only for a nonzero offset"
        fmu_inputs, _ = _run(onnx_model, obs)
        np.testing.assert_allclose(fmu_inputs, expected + (offset or [0.0])[0], rtol=0, atol=1e-12)
    for activation in ("relu", "elu", "leaky_relu"):
        other = copy.deepcopy(document)
        other["layers"][0]["activation"] = other["layers"][1]["activation"] = activation
        fmu_inputs, _ = _run(to_onnx(other), obs)
        np.testing.assert_allclose(fmu_inputs, NumpyPolicy(other).inputs(obs), rtol=0, atol=1e-12, err_msg=activation)


def test_bad_documents_and_options_are_refused(e2e):
    _, document = e2e
    for change, message in (
        (lambda d: d.update(format="other"), "not an auv-fmu-policy document"),
        (lambda d: d.update(version=99), "unsupported auv-fmu-policy version 99"),
        (lambda d: d["layers"][1].update(weights=d["layers"][1]["weights"][:, :3]), "do not take 64 inputs"),
        (lambda d: d["action"].update(offset=[0.0]), "action.offset has 1 values, the network 3 outputs"),
        (lambda d: d["layers"][0].update(activation="swish"), "unknown activation 'swish'"),
    ):
        bad = copy.deepcopy(document)
        bad["layers"] = [dict(layer, weights=np.array(layer["weights"])) for layer in bad["layers"]]
        change(bad)
        with pytest.raises(ValueError, match=message):
            to_onnx(bad)
    with pytest.raises(ValueError, match="precision 'float16'"):
        to_onnx(document, "float16")


def test_a_bad_format_is_a_one_line_usage_error(capsys, tmp_path):
    with pytest.raises(SystemExit) as exit_info:
        main(["export", str(tmp_path), str(tmp_path / "x.onnx"), "--format", "tflite"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--format" in err and "invalid choice: 'tflite'" in err


def test_a_residual_policy_exports_with_its_residual_input_and_scale(model):
    """The committed residual agent: its ONNX graph gives the numpy policy's residual inputs, and its metadata name
    the residual input and the autopilots it keeps on."""
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "policies" / "residual_rudder.json"
    document = json.loads(path.read_text())
    onnx_model = to_onnx(document)
    obs = _observations(200, 17, seed=3)
    inputs, _ = _run(onnx_model, obs)
    policy = NumpyPolicy.load(path)
    want = np.array([policy.inputs(o) for o in obs.astype(np.float64)])
    np.testing.assert_allclose(inputs, want, rtol=1e-5, atol=1e-6)
    meta = metadata_of(onnx_model)
    assert json.loads(meta["action.variables"]) == ["delta_r_residual"]
    assert json.loads(meta["observation.variables"]) == [*model.names("obs_ct"), "delta_r_autopilot"]
    assert all(json.loads(meta["autopilots"]).values())


def test_collect_exports_each_run_and_keeps_its_record(ct_run, tmp_path, fmu_path, capsys):
    """`auv-fmu-gym collect RUN --into DIR`: the run's best policy as DIR/policies/NAME.json (the same document
    `export` writes) and its run.json, validation.csv and progress.csv (gzipped) in DIR/training/NAME; an unfinished
    folder is refused before anything is written."""
    import gzip

    into = tmp_path / "experiment"
    assert main(["--fmu", fmu_path, "collect", str(ct_run), "--into", str(into)]) == 0
    alone = tmp_path / "alone.json"
    assert main(["--fmu", fmu_path, "export", str(ct_run), str(alone)]) == 0
    collected = json.loads((into / "policies" / "ct.json").read_text())
    direct = json.loads(alone.read_text())
    assert collected["layers"] == direct["layers"] and collected["observation"] == direct["observation"]
    record = into / "training" / "ct"
    assert (record / "run.json").read_text() == (ct_run / "run.json").read_text()
    assert (record / "validation.csv").read_text() == (ct_run / "validation.csv").read_text()
    assert gzip.decompress((record / "progress.csv.gz").read_bytes()) == (ct_run / "progress.csv").read_bytes()
    unfinished = tmp_path / "unfinished"
    unfinished.mkdir()
    assert main(["--fmu", fmu_path, "collect", str(ct_run), str(unfinished), "--into", str(tmp_path / "other")]) == 2
    assert "not finished (no run.json)" in capsys.readouterr().err and not (tmp_path / "other").exists()
