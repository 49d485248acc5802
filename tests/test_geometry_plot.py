"""The three-view PNG of a card's geometry (datcomkit.geometry_plot) and `datcomkit plot --geometry`."""

from __future__ import annotations

import io

import pytest
from click.testing import CliRunner

from datcomkit.cli import main
from tests.conftest import SAMPLES

pytest.importorskip("matplotlib", reason="the three-view needs matplotlib (the 'plot' extra)")

from matplotlib.image import imread  # noqa: E402 - after the skip

from datcomkit.geometry_plot import geometry_image  # noqa: E402

FILES = [(SAMPLES / "freya.dcm", "card"), (SAMPLES / "ux6.out", "out"), (SAMPLES / "own_transport_ft.out", "out")]


def _pixels(png: bytes):
    image = imread(io.BytesIO(png), format="png")
    return image, image[..., :3].reshape(-1, 3)


@pytest.mark.parametrize("path, kind", FILES, ids=lambda v: getattr(v, "name", v))
def test_the_png_has_its_size_and_a_drawing(path, kind):
    png, lines = geometry_image(str(path), kind, dpi=50)
    image, pixels = _pixels(png)
    assert image.shape[:2] == (375, 500)  # FIGSIZE 10 x 7.5 in at 50 dpi
    colours = {tuple(p) for p in (pixels * 255).round().astype(int)}
    assert len(colours) > 100  # fills, outlines, markers, text, anti-aliasing: not a blank canvas
    background = (pixels > 0.99).all(axis=1).mean()
    assert background < 0.9  # the drawing covers more than a tenth of the image
    assert any(line.startswith("CG = DATCOM's moment reference") for line in lines)


def test_a_card_has_no_neutral_point_and_an_output_may():
    _, card_lines = geometry_image(str(SAMPLES / "freya.dcm"), "card", dpi=30)
    assert any(line.startswith("no neutral point: a card") for line in card_lines)
    _, out_lines = geometry_image(str(SAMPLES / "ux6.out"), "out", dpi=30)
    assert any(line.startswith("neutral point x 0.271") for line in out_lines)
    # the transport does not trim without its airframe file: said, not drawn
    _, transport_lines = geometry_image(str(SAMPLES / "own_transport_ft.out"), "out", dpi=30)
    assert any(line.startswith("no neutral point:") for line in transport_lines)


def test_the_command_writes_stem_geometry_png(tmp_path):
    result = CliRunner().invoke(main, ["plot", "--geometry", str(SAMPLES / "ux6.out"), "-o", str(tmp_path),
                                       "--dpi", "30"])
    assert result.exit_code == 0, result.output
    target = tmp_path / "ux6_geometry.png"
    assert f"wrote {target}" in result.output and "neutral point x" in result.output
    assert target.read_bytes().startswith(b"\x89PNG")
    assert [p.name for p in tmp_path.iterdir()] == ["ux6_geometry.png"]


def test_the_command_refuses_sweep_options_with_geometry(tmp_path):
    result = CliRunner().invoke(main, ["plot", "--geometry", str(SAMPLES / "freya.dcm"), "--against", "X",
                                       "-o", str(tmp_path)])
    assert result.exit_code != 0 and "--geometry" in result.output


def test_a_card_with_nothing_to_draw_is_refused_with_what_it_lacks(tmp_path):
    card = tmp_path / "flight_only.dcm"
    card.write_text(" $FLTCON NMACH=1.0, MACH(1)=0.2$\nNEXT CASE\n")
    result = CliRunner().invoke(main, ["plot", "--geometry", str(card), "-o", str(tmp_path / "plots")])
    assert result.exit_code == 1
    assert "nothing to draw" in result.output and "no $BODY" in result.output and "no $WGPLNF" in result.output
    assert not (tmp_path / "plots" / "flight_only_geometry.png").exists()
