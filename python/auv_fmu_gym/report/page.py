"""The report as one HTML file: inline style, figures as PNG data URIs, no script and nothing fetched, so that it
opens the same offline, from a mail attachment or from a CI artifact."""

from __future__ import annotations

import base64
import html
import re
from dataclasses import dataclass, field

# A cell that reads as a figure (a number, a percentage, an interval, or `-` for none) is aligned right.
_NUMBER = re.compile(r"^[-+]?(\d[\d.]*%?( \[[-+\d., ]+\])?|-)$")


def _td(text: str) -> str:
    kind = ' class="number"' if _NUMBER.match(text) else ""
    return f"<td{kind}>{html.escape(text)}</td>"


STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em auto; max-width: 1320px;
       padding: 0 1em; color: #1d1d1f; line-height: 1.45; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ddd; }
p.lead { color: #555; margin-top: 0; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.88em; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; white-space: nowrap; }
th { background: #f4f4f6; } td.number { text-align: right; } caption { text-align: left; font-weight: 600; }
details { margin: 0.6em 0; } summary { cursor: pointer; color: #333; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { color: #555; font-size: 0.9em; } code { background: #f4f4f6; padding: 0 0.2em; }
"""


@dataclass
class Table:
    """A table of text cells with its caption; `groups` spans columns above the header ((label, span), ...)."""

    id: str
    caption: str
    header: list[str]
    body: list[list[str]]
    groups: list[tuple[str, int]] = field(default_factory=list)
    folded: bool = False  # shown closed, in a <details> a reader opens

    def html(self) -> str:
        parts = [f'<table id="{self.id}">', f"<caption>{html.escape(self.caption)}</caption>"]
        if self.groups:
            parts.append("<tr>" + "".join(f'<th colspan="{n}">{html.escape(g)}</th>' for g, n in self.groups) + "</tr>")
        parts.append("<tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in self.header) + "</tr>")
        for row in self.body:
            parts.append("<tr>" + "".join(_td(c) for c in row) + "</tr>")
        parts.append("</table>")
        table = "\n".join(parts)
        if self.folded:
            return f"<details><summary>{html.escape(self.caption)}</summary>\n{table}\n</details>"
        return table


@dataclass
class Figure:
    id: str
    caption: str
    png: bytes

    def html(self) -> str:
        data = base64.b64encode(self.png).decode("ascii")
        alt = html.escape(self.caption.split(":")[0])
        return (
            f'<figure id="{self.id}"><img alt="{alt}" src="data:image/png;base64,{data}">'
            f"<figcaption>{html.escape(self.caption)}</figcaption></figure>"
        )


@dataclass
class Section:
    title: str
    text: str
    parts: list[Table | Figure]


def render(title: str, lead: str, sections: list[Section], footer: str) -> str:
    body = [f"<h1>{html.escape(title)}</h1>", f'<p class="lead">{html.escape(lead)}</p>']
    for s in sections:
        body.append(f"<h2>{html.escape(s.title)}</h2>")
        if s.text:
            body.append(f"<p>{html.escape(s.text)}</p>")
        body += [p.html() for p in s.parts]
    body.append(f'<p class="lead">{html.escape(footer)}</p>')
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{html.escape(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
        + "\n".join(body)
        + "\n</body>\n</html>\n"
    )
