"""The module's registry: built-ins as `randcuts list`, plugins with typed errors."""
import json

import pytest

import randcuts
from conftest import run_cli


def test_methods_match_randcuts_list():
    cli = json.loads(run_cli("list", "--json").stdout)
    ours = {m.name: m for m in randcuts.methods()}
    for entry in cli:
        m = ours[entry["name"]]
        assert m.description == entry["description"]
        assert ",".join(m.kinds) == entry["kinds"]
        assert [(o.name, o.default, o.help) for o in m.options.values()] == \
               [(o["name"], o["default"], o["help"]) for o in entry["options"]]
        assert m.origin == "built-in"
    assert randcuts.method("mincut").defaults["s"] == "0.05"
    with pytest.raises(randcuts.InvalidArgumentError, match="unknown method 'nope'"):
        randcuts.method("nope")


def test_load_plugin(plugin_path, small_mesh_path, tmp_path):
    randcuts.load_plugin(plugin_path)
    assert randcuts.load_plugin(plugin_path) == []  # loading the same file twice is a no-op
    m = randcuts.method("geodesic-ball")
    assert m.origin.endswith("librandcuts_test_plugin.so")
    assert any(p["methods"] == ["geodesic-ball"] for p in randcuts.plugins())
    assert randcuts.provenance()["plugins"][0]["methods"] == ["geodesic-ball"]
    csv = tmp_path / "pf.csv"
    run_cli("--plugin", plugin_path, "partition", small_mesh_path, "-m", "geodesic-ball", "-n", 20, "-o", csv)
    from conftest import read_pf_csv
    pf = randcuts.partition_function(small_mesh_path, method="geodesic-ball", samples=20)
    assert (pf.values == read_pf_csv(csv)[1]).all()


def test_plugin_errors(tmp_path):
    missing = str(tmp_path / "none.so")
    with pytest.raises(randcuts.PluginError, match=f"^plugin {missing}: no such file$"):
        randcuts.load_plugin(missing)
    not_a_library = tmp_path / "text.so"
    not_a_library.write_text("hello")
    with pytest.raises(randcuts.PluginError, match="not a loadable shared library"):
        randcuts.load_plugin(str(not_a_library))
    with pytest.raises(randcuts.PluginError, match="is a folder"):
        randcuts.load_plugin(str(tmp_path))
