"""Helpers shared by the project's study scripts (validation/*)."""


def pack_input(template, count, H, threads, D=None):
    """The demPackBed input of a tutorial (its constant/packBed, path `template`) for a bed of
    `count` particles in a column of height H (and diameter D, if given), packed with
    `threads` threads, writing packedBed.restart.tmp (renamed by the caller when complete)
    and packedBed.vtp in the folder it runs in."""
    repl = {"count": f"count            {count}",
            "cylinderHeight": f"cylinderHeight   {H}",
            "output": "output      packedBed.restart.tmp",
            "vtp": "vtp         packedBed.vtp",
            "threads": f"threads     {threads}"}
    if D is not None:
        repl["cylinderDiameter"] = f"cylinderDiameter {D}"
    lines = []
    for line in open(template).read().splitlines():
        k = line.split()[0] if line.split() else ""
        lines.append(repl.get(k, line))
    return "\n".join(lines) + "\n"
