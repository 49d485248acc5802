"""The AC3D model of a card's geometry, read back with a small parser of this test's own."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import pytest

import datcomkit
from datcomkit.aero.geometry import card_geometry, geometry_of
from datcomkit.errors import EmitError
from datcomkit.targets.ac3d import emit_ac3d
from tests.conftest import SAMPLES
from tests.test_geometry import NO_BODY_CARD

TRAINER = Path(__file__).parent / "data" / "own_trainer_ft" / "own_trainer_ft.dcm"
EVERYTHING = {"Fuselage", "Wing", "Flap", "LeftAileron", "RightAileron", "HorizontalTail", "Elevator", "VerticalTail"}
EXPECTED = {
    SAMPLES / "freya.dcm": {"Fuselage", "Wing", "Flap"},  # its ailerons overlap the flap (elevons): not drawn
    SAMPLES / "ux6.dcm": {"Fuselage", "Wing"},
    SAMPLES / "own_transport_ft.dcm": EVERYTHING,
    TRAINER: EVERYTHING,
}
NUMBER = re.compile(r"-?(\d+(\.\d*)?|\.\d+)(e[-+]\d+)?")


def parse(text: str) -> dict:
    """{"header", "materials", "kids", "objects": [{"name", "vertices", "surfaces": [(mat, [refs])]}]}: the
    subset of the AC3D format the emitter writes, each count checked against what follows it."""
    lines = iter(text.splitlines())
    model = {"header": next(lines), "materials": 0, "objects": []}
    line = next(lines)
    while line.startswith("MATERIAL "):
        model["materials"] += 1
        line = next(lines)
    assert line == "OBJECT world"
    line = next(lines)
    if line.startswith("name "):
        line = next(lines)
    kind, kids = line.split()
    assert kind == "kids"
    model["kids"] = int(kids)
    for line in lines:
        assert line == "OBJECT poly", line
        obj = {"name": None, "vertices": [], "surfaces": []}
        key, value = next(lines).split(" ", 1)
        assert key == "name" and value.startswith('"') and value.endswith('"')
        obj["name"] = value[1:-1]
        key, count = next(lines).split()
        assert key == "numvert"
        for _ in range(int(count)):
            fields = next(lines).split()
            assert len(fields) == 3 and all(NUMBER.fullmatch(f) for f in fields), fields
            assert all(len(re.sub(r"e.*|[-.]", "", f).lstrip("0")) <= 6 for f in fields), fields  # %.6g
            obj["vertices"].append(tuple(float(f) for f in fields))
        key, count = next(lines).split()
        assert key == "numsurf"
        for _ in range(int(count)):
            assert next(lines) == "SURF 0x10"
            key, mat = next(lines).split()
            assert key == "mat"
            key, refs = next(lines).split()
            assert key == "refs"
            indices = []
            for _ in range(int(refs)):
                index, u, v = next(lines).split()
                indices.append(int(index))
            obj["surfaces"].append((int(mat), indices))
        assert next(lines) == "kids 0"
        model["objects"].append(obj)
    return model


def _volume(vertices, faces) -> float:
    total = 0.0
    for face in faces:
        a = vertices[face[0]]
        for b, c in zip((vertices[i] for i in face[1:-1]), (vertices[i] for i in face[2:])):
            total += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (
                b[0] * c[1] - b[1] * c[0])
    return total / 6.0


def _emit(path):
    geometry = card_geometry(datcomkit.read_card(path).effective())
    return geometry, parse(emit_ac3d(geometry, path.stem))


@pytest.mark.parametrize("path", sorted(EXPECTED), ids=lambda p: p.stem)
def test_the_model_parses_back_with_its_counts_and_names(path):
    geometry, model = _emit(path)
    assert model["header"] == "AC3Db"
    assert model["materials"] >= 1
    assert model["kids"] == len(model["objects"])
    names = [obj["name"] for obj in model["objects"]]
    assert len(names) == len(set(names))
    assert set(names) == EXPECTED[path]
    for obj in model["objects"]:
        assert obj["vertices"] and obj["surfaces"], obj["name"]
        for mat, refs in obj["surfaces"]:
            assert 0 <= mat < model["materials"]
            assert len(refs) >= 3 and len(set(refs)) == len(refs)
            assert all(0 <= i < len(obj["vertices"]) for i in refs), obj["name"]


@pytest.mark.parametrize("path", sorted(EXPECTED), ids=lambda p: p.stem)
def test_every_vertex_is_inside_the_geometry(path):
    geometry, model = _emit(path)
    (x0, x1), (y0, y1), (z0, z1) = geometry.bounds()
    # the bounds are of the chord lines; the skin stands off them by at most half the thickest section
    slack = max(s.thickness * max(c.chord for c in s.sections) for s in geometry.surfaces) / 2.0 + 1e-6
    for obj in model["objects"]:
        for xa, ya, za in obj["vertices"]:
            x, y, z = xa, -za, ya  # AC3D's axes (x aft, y up, z to port) back to DATCOM's
            assert x0 - slack <= x <= x1 + slack and y0 - slack <= y <= y1 + slack and z0 - slack <= z <= z1 + slack


@pytest.mark.parametrize("path", sorted(EXPECTED), ids=lambda p: p.stem)
def test_every_object_is_closed_and_wound_outward(path):
    _, model = _emit(path)
    for obj in model["objects"]:
        edges = Counter()
        for _, refs in obj["surfaces"]:
            edges.update(zip(refs, refs[1:] + refs[:1]))
        # closed and consistently wound: every edge is walked once each way, by two polygons
        assert all(edges[(b, a)] == n == 1 for (a, b), n in edges.items()), obj["name"]
        assert _volume(obj["vertices"], [refs for _, refs in obj["surfaces"]]) > 0.0, obj["name"]


def test_ailerons_are_on_their_sides_and_the_frame_is_y_up():
    geometry, model = _emit(SAMPLES / "own_transport_ft.dcm")
    objects = {obj["name"]: obj["vertices"] for obj in model["objects"]}
    # DATCOM's y (starboard) is AC3D's -z
    assert all(-z > 0 for _, _, z in objects["RightAileron"])
    assert all(-z < 0 for _, _, z in objects["LeftAileron"])
    # the vertical tail reaches ZV + SSPN = 27 ft up: AC3D's y
    assert max(y for _, y, _ in objects["VerticalTail"]) == pytest.approx(27.0 * 0.3048, abs=0.01)
    assert max(x for x, _, _ in objects["Fuselage"]) == pytest.approx(104.0 * 0.3048)


def test_a_card_without_body_has_no_fuselage():
    geometry = geometry_of(datcomkit.reads_card(NO_BODY_CARD).effective()[0])
    model = parse(emit_ac3d(geometry, "no body"))
    assert [obj["name"] for obj in model["objects"]] == ["Wing", "VentralFin"]


def test_nothing_to_draw_is_an_error():
    card = datcomkit.reads_card(" $FLTCON NMACH=1.0, MACH(1)=0.2$\nNEXT CASE\n")
    with pytest.raises(EmitError, match="no body or lifting surface"):
        emit_ac3d(geometry_of(card.effective()[0]), "empty")
