import importlib.util
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_tuning_plots_script_draws_every_figure(tmp_path, capsys):
    spec = importlib.util.spec_from_file_location("tuning_plots", ROOT / "examples" / "tuning_plots.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.main([str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.glob("tuning_*.png"))
    assert names == sorted(p.name for p in (ROOT / "docs" / "images").glob("tuning_*.png"))
    for png in tmp_path.glob("tuning_*.png"):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert 10_000 < png.stat().st_size < 150_000
    table = capsys.readouterr().out
    assert "| drive 1 m, limit 1 m/s | unwind |" in table
