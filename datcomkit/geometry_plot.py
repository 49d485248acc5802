"""A three-view PNG of the aircraft as its DATCOM card describes it (:mod:`datcomkit.aero.geometry`).

Top, side and front views in metres, DATCOM's axes (x aft from the card's origin, y starboard, z
up), equal scales, the nose to the left; the front view is seen from ahead, so starboard is on its
left.  Drawn: the body, the lifting surfaces' chord-line outlines (twist and incidence included),
the control surfaces, the CG (XCG, ZCG: DATCOM's moment reference too) and the given marks (the
neutral point), each labelled.  matplotlib is imported only when a figure is made, as in
:mod:`datcomkit.plot`, and only its object API on the Agg canvas is used: no pyplot state.
"""

from __future__ import annotations

import io
import math
import textwrap
from typing import TYPE_CHECKING

from .aero.geometry import Geometry, Surface, card_geometry

if TYPE_CHECKING:
    from matplotlib.figure import Figure

FIGSIZE = (10.0, 7.5)  # inches: 1000 x 750 pixels at dpi 100
SURFACE_COLOUR = "#4c72b0"
BODY_COLOUR = "#8c8c8c"
CONTROL_COLOUR = "#dd8452"
NOTES_SHOWN = 10  # the geometry's notes written on the figure (all are printed)
MARKERS = ("^", "s", "D", "v", "P", "X")


def _figure_classes():
    from .plot import _matplotlib

    return _matplotlib()


def _control_outlines(geometry: Geometry) -> list[list[tuple[float, float, float]]]:
    """Each control surface's outline (hinge line, then trailing edge back) [m], per side it is on."""
    out = []
    for control in geometry.controls:
        surface = geometry.surface(control.surface)
        if surface is None:
            continue
        points = []
        for station, end in ((control.span_in, 0), (control.span_out, 0), (control.span_out, 1), (control.span_in, 1)):
            section = surface.section_at(station)
            points.append(surface.point(section, surface.normal_at(station),
                                        1.0 if end else control.hinge_at(surface, station)))
        if control.side in ("both", "right"):
            out.append(points)
        if control.side in ("both", "left"):
            out.append([(x, -y, z) for x, y, z in points])
    return out


def _sides(surface: Surface) -> list[list[tuple[float, float, float]]]:
    outline = list(surface.outline())
    return [outline, [(x, -y, z) for x, y, z in outline]] if surface.mirrored else [outline]


VIEWS = (("top", 0, 1, "x [m] (aft)", "y [m] (starboard)"), ("side", 0, 2, "x [m] (aft)", "z [m] (up)"),
         ("front", 1, 2, "y [m] (starboard to the left: seen from ahead)", "z [m] (up)"))


def three_view(geometry: Geometry, *, title: str, marks: dict[str, tuple[float, float]] | None = None) -> Figure:
    """The three views of ``geometry`` (module docstring) as a matplotlib Figure on the Agg canvas; ``marks``
    maps a label to a point (x, z) [m] drawn in every view (y = 0).  ImportError without matplotlib."""
    figure_class, canvas_class = _figure_classes()
    figure = figure_class(figsize=FIGSIZE, layout="constrained")
    canvas_class(figure)
    grid = figure.add_gridspec(2, 2)
    axes = {"top": figure.add_subplot(grid[0, 0]), "side": figure.add_subplot(grid[1, 0]),
            "front": figure.add_subplot(grid[1, 1])}
    legend_axes = figure.add_subplot(grid[0, 1])
    legend_axes.axis("off")
    body = geometry.body
    points = {**({"CG = moment reference (XCG, ZCG)": geometry.cg} if geometry.cg is not None else {}),
              **(marks or {})}
    for view, i, j, xlabel, ylabel in VIEWS:
        ax = axes[view]
        if body is not None:
            _draw_body(ax, view, body)
        for surface in geometry.surfaces:
            for outline in _sides(surface):
                ax.fill([p[i] for p in outline], [p[j] for p in outline], facecolor=SURFACE_COLOUR, alpha=0.35,
                        edgecolor=SURFACE_COLOUR, linewidth=0.8)
        for outline in _control_outlines(geometry):
            ax.fill([p[i] for p in outline], [p[j] for p in outline], facecolor=CONTROL_COLOUR, alpha=0.8,
                    edgecolor=CONTROL_COLOUR, linewidth=0.6)
        for k, (label, (x, z)) in enumerate(points.items()):
            where = {"top": (x, 0.0), "side": (x, z), "front": (0.0, z)}[view]
            ax.plot(*where, marker="o" if k == 0 else MARKERS[(k - 1) % len(MARKERS)], color=f"C{k + 3}",
                    markersize=7, markeredgecolor="black", linestyle="none", label=label, zorder=5)
        ax.set_title(f"{view} view", fontsize="medium")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
    axes["front"].invert_xaxis()
    handles, labels = axes["side"].get_legend_handles_labels()
    handles.append(_patch(SURFACE_COLOUR, 0.35))
    labels.append("lifting surfaces (theoretical planform)")
    if geometry.controls:
        handles.append(_patch(CONTROL_COLOUR, 0.8))
        labels.append(", ".join(dict.fromkeys(c.name for c in geometry.controls)))
    if body is not None:
        handles.append(_patch(BODY_COLOUR, 0.5))
        labels.append("body")
    legend_axes.legend(handles, labels, loc="upper left", fontsize="small", frameon=False)
    shown = [textwrap.shorten(note, 75) for note in geometry.notes[:NOTES_SHOWN]]
    if len(geometry.notes) > NOTES_SHOWN:
        shown.append(f"... {len(geometry.notes) - NOTES_SHOWN} more notes (printed)")
    legend_axes.text(0.0, 0.45, "\n".join(shown), transform=legend_axes.transAxes, fontsize="x-small",
                     verticalalignment="top")
    figure.suptitle(title, fontsize="medium")
    return figure


def _patch(colour: str, alpha: float):
    from matplotlib.patches import Patch

    return Patch(facecolor=colour, alpha=alpha, edgecolor=colour)


def _draw_body(ax, view: str, body) -> None:
    if view == "top":
        ax.fill(list(body.x) + list(reversed(body.x)), list(body.radius) + [-r for r in reversed(body.radius)],
                facecolor=BODY_COLOUR, alpha=0.5, edgecolor="black", linewidth=0.8)
    elif view == "side":
        upper = [zc + h for zc, h in zip(body.z_center, body.half_height)]
        lower = [zc - h for zc, h in zip(body.z_center, body.half_height)]
        ax.fill(list(body.x) + list(reversed(body.x)), upper + list(reversed(lower)), facecolor=BODY_COLOUR,
                alpha=0.5, edgecolor="black", linewidth=0.8)
    else:
        widest = max(range(len(body.x)), key=lambda k: body.radius[k] * body.half_height[k])
        for k in range(len(body.x)):
            angles = [2.0 * math.pi * a / 48 for a in range(49)]
            ax.plot([body.radius[k] * math.cos(a) for a in angles],
                    [body.z_center[k] + body.half_height[k] * math.sin(a) for a in angles],
                    color="black" if k == widest else BODY_COLOUR, linewidth=0.8 if k == widest else 0.4)


def geometry_image(path: str, kind: str, *, dpi: int = 100) -> tuple[bytes, list[str]]:
    """The three-view PNG of the card (``kind`` "card") or of an output's echoed card (``kind`` "out") at
    ``path``, and the lines to print: what is marked and the geometry's notes.  The neutral point of an
    output comes from :func:`datcomkit.stability` (its compiled model at the trim, no airframe file); a card
    has none.  DatcomError when the file cannot be read or holds nothing to draw; ImportError without matplotlib."""
    from pathlib import Path

    from . import read_card, read_out
    from .errors import DatcomError, EmitError

    lines: list[str] = []
    marks: dict[str, tuple[float, float]] = {}
    result = None
    if kind == "card":
        lines.append("no neutral point: a card has no aerodynamic results (give the run's .out)")
        geometry = card_geometry(read_card(path).effective())
    else:
        from .aero.compiler import compile_model
        from .derive.stability import stability

        output = read_out(path)
        try:  # compiled once: its geometry is the one drawn (the echoed cards are parsed once)
            model = compile_model(output)
            result = stability(model)
        except DatcomError as error:
            model = None
            lines.append(f"no neutral point: {error}")
        geometry = model.geometry if model is not None and model.geometry is not None else card_geometry(
            output.effective())
    if geometry.body is None and not geometry.surfaces:
        raise EmitError("nothing to draw: the card describes no body and no lifting surface "
                        f"({'; '.join(geometry.notes)})", file=path)
    if result is not None:
        if result.neutral_point_x is None or geometry.cg is None:
            lines.append("no neutral point: the compiled model gives none")
        else:
            marks[f"neutral point (x {result.neutral_point_x:.4g} m, drawn at ZCG)"] = (
                result.neutral_point_x, geometry.cg[1])
            lines.append(f"neutral point x {result.neutral_point_x:.5g} m (DATCOM's axes), from the compiled "
                         "model's static stability (`datcomkit stability` without an airframe file)")
            lines += [f"  {note}" for note in result.notes]
    if geometry.cg is not None:
        lines.append(f"CG = DATCOM's moment reference (XCG, ZCG): x {geometry.cg[0]:.5g} m, z {geometry.cg[1]:.5g} m")
    lines += [f"note: {note}" for note in geometry.notes]
    title = (f"{Path(path).name}: length {geometry.length:.4g} m, span {geometry.span:.4g} m (card geometry, "
             "DATCOM's axes)")
    figure = three_view(geometry, title=title, marks=marks)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
    return buffer.getvalue(), lines
