"""The module on real assemblies (../shared/data beside the repository, as
the C++ tests read them; skipped without it): imported from their meshes,
planned, and the same product folder and plan as the command line's."""

import pytest

import asmplan
from conftest import SOURCE, run_cli

DATA = SOURCE.parent / "shared" / "data"
PRODUCTS = ["aplan/001_bourjault_pen_simple", "aplan/002_bourjault_pen_complex", "more/ikea_table_liden",
            "more/osu_cube", "aplan/004_shear_mold"]


@pytest.mark.skipif(not DATA.is_dir(), reason="no ../shared/data beside the repository")
@pytest.mark.parametrize("name", PRODUCTS)
def test_a_real_assembly_imports_and_plans_as_with_the_command_line(tmp_path, name):
    source = DATA / name / "manifest.json"  # else a folder of meshes
    if not source.exists():
        source = DATA / name / "meshes"
    product = asmplan.import_meshes(str(source), str(tmp_path / "py"))
    run_cli("import", str(source), "--out", str(tmp_path / "cli"), "--no-check")
    assert (tmp_path / "py" / "product.json").read_text() == (tmp_path / "cli" / "product.json").read_text()
    best = product.graph().best_plan()
    assert best and best.to_json() == run_cli("plan", str(tmp_path / "cli"), "--json")[1]
