"""The report's claims take each Adaptor's library from its manifest (report.chooses_among), and
say so where two compared Adaptors choose among different libraries."""

import json

from cobra_bringup.evaluation.report import chooses_among, claims
from cobra_local_nav.library import POLICIES_ENV


def adaptor(folder, name, gaits):
    (folder / name).mkdir()
    (folder / name / "manifest.json").write_text(json.dumps({"name": name, "library_sha256": {g: "x" for g in gaits}}))


def test_each_adaptor_is_judged_over_the_library_its_manifest_names(tmp_path, monkeypatch):
    new = ["residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]
    adaptor(tmp_path, "adaptive", new)
    adaptor(tmp_path, "sac", [f"M{i}" for i in range(1, 7)])
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "manifest.json").write_text("{")
    monkeypatch.setenv(POLICIES_ENV, str(tmp_path))
    assert chooses_among("adaptive") == new
    assert chooses_among("broken") == chooses_among("missing") == [f"M{i}" for i in range(1, 7)]
    returns = {m: {t: {"mean": v, "std": 1.0, "n": 10} for t in ("T7", "T8")}
               for m, v in (("adaptive", 60.0), ("sac", 50.0), ("dr", 40.0), ("residual_T4", 70.0), ("M1", 30.0))}
    said = "\n".join(claims(returns, None))
    assert "**Ours / best Mi** (residual_T4)" in said and "**SAC / best Mi** (M1)" in said
    assert "over different libraries: decSAC chooses among the new library, SAC among M1-M6" in said
