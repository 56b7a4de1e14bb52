"""A test's timeline as a small PNG: factor phases, the safety mode, and where each person was.

Drawn with Pillow, in the worker right after the test (so a campaign's report
does not draw a thousand of them one after the other: it reads them); the
report embeds it, so the report stays one file.  Three panels share the time
axis: each factor's phase, the safety mode, each person's region, every value
on a row named after it.  A vertical line marks each of the twin's events,
coloured by its class (EVENT_COLOURS).  matplotlib drew the same picture in
0.14 s a test, most of it laying out tick labels: a tenth of a direct test;
Pillow draws it in a few milliseconds.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any

from cobot_safety.encodings import EventClass
from cobot_safety.model.cell import Cell
from cobot_safety.model.names import SAFETY_MODE

# the line drawn at each of the twin's events, by class: an accident red, an incident orange, a passive contact grey
EVENT_COLOURS = {EventClass.ACCIDENT.value: (220, 0, 0), EventClass.INCIDENT.value: (255, 140, 0),
                 EventClass.PASSIVE.value: (128, 128, 128)}
LINES = ((31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189), (140, 86, 75))  # one a series
SIZE = (640, 288)  # pixels
LEFT, RIGHT, TOP, BOTTOM, GAP = 78, 6, 16, 22, 6  # margins around the three panels


def timeline_label(test: int) -> str:
    """The plot's title, where the worker draws it and where the report draws one it cannot read."""
    return f"test {test}"


def _font(size: int) -> Any:
    from PIL import ImageFont

    return ImageFont.load_default(size)


def png(timeline: dict[str, Any], cell: Cell, title: str) -> bytes:
    """The timeline plot as PNG bytes."""
    from PIL import Image, ImageDraw

    names = cell.variable_values()
    end = float(timeline["end"]) or 1.0
    values = timeline["values"]
    image = Image.new("RGB", SIZE, "white")
    draw = ImageDraw.Draw(image)
    small = _font(9)
    phases = [f.phase for f in cell.factors if f.phase in values]
    persons = {p: line for p, line in sorted(timeline["persons"].items()) if line}
    panels = [(names[phases[0]] if phases else [], [(p, values[p]) for p in phases]),
              (names[SAFETY_MODE], [(SAFETY_MODE, values[SAFETY_MODE])] if SAFETY_MODE in values else []),
              (names["hloc"], list(persons.items()))]
    width = SIZE[0] - LEFT - RIGHT
    height = (SIZE[1] - TOP - BOTTOM - 2 * GAP) / 3

    def x(t: float) -> float:
        return LEFT + width * min(max(t, 0.0), end) / end

    for k, (rows, series) in enumerate(panels):
        top = TOP + k * (height + GAP)
        box = (LEFT, top, LEFT + width, top + height)
        draw.rectangle(box, outline=(0, 0, 0))
        count = max(len(rows), 1)

        def y(v: float, top: float = top, count: int = count) -> float:
            return top + height - (v + 0.5) * height / count

        for i, row in enumerate(rows):
            draw.line((LEFT, y(i), LEFT + width, y(i)), fill=(235, 235, 235))
            draw.text((LEFT - 4, y(i)), str(row), fill=(0, 0, 0), font=small, anchor="rm")
        legend = LEFT + width - 4
        for j, (label, points) in enumerate(reversed(series)):
            colour = (0, 0, 0) if label == SAFETY_MODE else LINES[(len(series) - 1 - j) % len(LINES)]
            _step(draw, [(x(float(t)), y(float(v))) for t, v in points], x(end), colour)
            if label != SAFETY_MODE:
                draw.text((legend, top + 2), str(label), fill=colour, font=small, anchor="ra")
                legend -= draw.textlength(str(label), font=small) + 8
    for event in timeline.get("events", timeline.get("accidents", [])):  # a timeline kept before the classes
        colour = EVENT_COLOURS.get(event.get("class", EventClass.ACCIDENT.value), EVENT_COLOURS["accident"])
        at = x(float(event["time"]))
        draw.line((at, TOP, at, SIZE[1] - BOTTOM), fill=colour, width=1)
    axis = SIZE[1] - BOTTOM
    tick = 10.0 if end > 20 else 5.0 if end > 5 else 1.0
    for i in range(int(end / tick) + 1):
        draw.line((x(i * tick), axis, x(i * tick), axis + 3), fill=(0, 0, 0))
        draw.text((x(i * tick), axis + 4), f"{i * tick:g}", fill=(0, 0, 0), font=small, anchor="ma")
    draw.text((LEFT + width, SIZE[1] - 1), "sim time [s]", fill=(0, 0, 0), font=small, anchor="rd")
    draw.text((LEFT + width / 2, 2), title, fill=(0, 0, 0), font=_font(11), anchor="ma")
    buffer = io.BytesIO()
    image.save(buffer, format="PNG")
    return buffer.getvalue()


def _step(draw: Any, points: Sequence[tuple[float, float]], right: float, colour: tuple[int, int, int]) -> None:
    """A step line through the change points, held to the right edge."""
    if not points:
        return
    path = [points[0]]
    for px, py in points[1:]:
        path += [(px, path[-1][1]), (px, py)]
    path.append((right, path[-1][1]))
    draw.line(path, fill=colour, width=2)
