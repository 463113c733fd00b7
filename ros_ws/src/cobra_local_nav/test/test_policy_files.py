import json
import pickle

import pytest
import torch

from cobra_local_nav.policy_files import PolicyFileError, check_shapes, load_policy, save_policy
from cobra_local_nav.networks import SquashedGaussianActor

MANIFEST = {"name": "M1", "kind": "gait", "terrains": ["T1"], "steps": 10, "seed": 0,
            "final_eval_return": 1.0, "obs_dim": 21, "act_dim": 43, "hidden": [8, 8]}


def saved(tmp_path):
    actor = SquashedGaussianActor(21, 43, (8, 8))
    save_policy(tmp_path / "M1", actor.state_dict(), MANIFEST)
    return actor, tmp_path / "M1"


def test_round_trip(tmp_path):
    actor, folder = saved(tmp_path)
    tensors, manifest = load_policy(folder, expect={"kind": "gait", "obs_dim": 21})
    check_shapes(actor, tensors, "M1")
    other = SquashedGaussianActor(21, 43, (8, 8))
    other.load_state_dict(tensors)
    assert all(torch.equal(a, b) for a, b in zip(actor.state_dict().values(), other.state_dict().values()))
    assert manifest["name"] == "M1" and len(manifest["sha256"]) == 64 and manifest["commit"]


def test_corrupt_missing_and_mismatched_files_are_refused(tmp_path):
    actor, folder = saved(tmp_path)
    with pytest.raises(PolicyFileError, match="expected 'adaptor'"):
        load_policy(folder, expect={"kind": "adaptor"})
    with pytest.raises(PolicyFileError, match="do not fit"):
        check_shapes(SquashedGaussianActor(21, 43, (16, 16)), load_policy(folder)[0], "M1")
    data = bytearray((folder / "weights.safetensors").read_bytes())
    data[-5] ^= 0xFF
    (folder / "weights.safetensors").write_bytes(bytes(data))
    with pytest.raises(PolicyFileError, match="checksum"):
        load_policy(folder)
    (folder / "manifest.json").write_text("{not json")
    with pytest.raises(PolicyFileError, match="not valid JSON"):
        load_policy(folder)
    (folder / "manifest.json").write_text(json.dumps({"name": "M1"}))
    with pytest.raises(PolicyFileError, match="lacks"):
        load_policy(folder)
    with pytest.raises(PolicyFileError, match="missing"):
        load_policy(tmp_path / "nowhere")


class Evil:
    def __reduce__(self):
        import os
        return (os.system, ("touch PWNED",))


def test_a_planted_pickle_is_never_executed(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    actor, folder = saved(tmp_path)
    payload = pickle.dumps({"actor": Evil()})
    (folder / "weights.safetensors").write_bytes(payload)
    manifest = json.loads((folder / "manifest.json").read_text())
    import hashlib
    manifest["sha256"] = hashlib.sha256(payload).hexdigest()      # even with a matching checksum
    (folder / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(PolicyFileError, match="cannot read"):
        load_policy(folder)
    (tmp_path / "ckpt.pt").write_bytes(payload)                   # and checkpoints load weights_only
    with pytest.raises(pickle.UnpicklingError):
        torch.load(tmp_path / "ckpt.pt", weights_only=True)
    assert not (tmp_path / "PWNED").exists()
