"""Markdown and LaTeX table formatting (the only place tables are formatted)."""


def markdown_table(header, rows):
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) if rows else len(str(h))
              for i, h in enumerate(header)]
    def line(cells):
        return "| " + " | ".join(str(c).ljust(w) for c, w in zip(cells, widths)) + " |"
    out = [line(header), "| " + " | ".join("-" * w for w in widths) + " |"]
    out += [line(r) for r in rows]
    return "\n".join(out)


def latex_escape(s):
    return str(s).replace("_", r"\_").replace("%", r"\%").replace("&", r"\&")


def latex_table(header, rows, caption=""):
    cols = "l" + "r" * (len(header) - 1)
    out = [r"\begin{table}[t]", r"\centering", r"\begin{tabular}{" + cols + "}", r"\hline",
           " & ".join(latex_escape(h) for h in header) + r" \\", r"\hline"]
    out += [" & ".join(latex_escape(c) for c in r) + r" \\" for r in rows]
    out += [r"\hline", r"\end{tabular}"]
    if caption:
        out.append(r"\caption{" + latex_escape(caption) + "}")
    out.append(r"\end{table}")
    return "\n".join(out) + "\n"


def provenance_line(meta_path):
    """'Data set ..., seed ..., revision ...' from a run's JSON metadata."""
    import json
    import os
    if not meta_path or not os.path.exists(meta_path):
        return ""
    with open(meta_path) as f:
        j = json.load(f)
    rev = j.get("git_revision", "?")
    opts = j.get("options") or {}
    seed = opts.get("seed", (j.get("config") or {}).get("seed"))
    inputs = j.get("inputs") or {}
    data = (j.get("dataset") or {}).get("root") or inputs.get("dataset") or ""
    meshes = [os.path.basename(m.get("path", "")) for m in inputs.get("meshes", [])]
    parts = []
    if data:
        parts.append(f"data set {os.path.basename(str(data).rstrip('/'))}")
    if meshes:
        parts.append("meshes " + ", ".join(meshes[:8]) + (" ..." if len(meshes) > 8 else ""))
    if seed is not None:
        parts.append(f"seed {seed}")
    if opts.get("full") is not None:
        parts.append("full size" if opts.get("full") else "default size")
    parts.append(f"revision {rev}")
    return "*" + "; ".join(parts) + "*"
