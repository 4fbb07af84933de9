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


def shell(cmd, cwd, log=None, who="study"):
    """Run cmd in bash in cwd with the project's environment (etc/bashrc); its output goes to
    the file log in cwd (appended) or nowhere. A failure stops the study naming the command.
    The command runs in its own process group (same session, so the same scheduler group and
    nice): a study that stops (SIGTERM made SystemExit,
    Ctrl-C) ends it and what it started (the solver) too, instead of leaving them running."""
    import os
    import signal
    import subprocess
    top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = f". {top}/etc/bashrc > /dev/null 2>&1 && "
    with open(os.path.join(cwd, log), "a") if log else open(os.devnull, "w") as out:
        p = subprocess.Popen(["bash", "-c", env + cmd], cwd=cwd, stdout=out,
                             stderr=subprocess.STDOUT, process_group=0)
        try:
            rc = p.wait()
        except BaseException:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            p.wait()
            raise
    if rc:
        raise SystemExit(f"{who}: '{cmd}' failed in {cwd}" + (f" (log {log})" if log else ""))


def time_folders(case):
    """The case's time folders after 0, as numbers, sorted."""
    import os
    ts = []
    for d in os.listdir(case):
        try:
            if float(d) > 0 and os.path.isdir(os.path.join(case, d)):
                ts.append(float(d))
        except ValueError:
            pass
    return sorted(ts)


def steady_answer(case):
    """The newest postProcessing/bedStatistics/<t>/steady.dat of the case as a dict of
    word lists (status, onset, window, and per quantity: mean se halfWidth95 ...), or None."""
    import glob
    import os
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "bedStatistics", "*",
                                          "steady.dat")),
                   key=lambda f: float(os.path.basename(os.path.dirname(f))))
    if not files:
        return None
    st = {}
    for line in open(files[-1]):
        if line.startswith("#") or not line.strip():
            continue
        k, *v = line.split()
        st[k] = v
    return st


def solver_wall_time(case):
    """Wall and simulated seconds of every lsfbDemFoam invocation of the case (its
    log.lsfbDemFoam*); an interrupted one counts up to its last step."""
    import glob
    import os
    import re
    wall = sim = 0.0
    for log in sorted(glob.glob(os.path.join(case, "log.lsfbDemFoam*"))):
        text = open(log).read()
        m = re.search(r"^Summary: simulated ([0-9.eE+-]+) s in ([0-9.eE+-]+) s wall", text, re.M)
        if m:
            sim += float(m.group(1))
            wall += float(m.group(2))
            continue
        el = re.findall(r"elapsed (\d+):(\d\d):(\d\d)", text)
        if el:
            h, mi, se = (int(x) for x in el[-1])
            wall += 3600 * h + 60 * mi + se
    return wall, sim


def run_to_convergence(case, Q, maxTime, threads, who="study", preset=None, batches=5):
    """Run (or continue) the case at flow rate Q [L/min] until its bedStatistics monitor says
    converged, or to maxTime simulated; a converged run, or one already at maxTime, is left
    alone. `preset`: the time steps of the case's system/presets (lsfbCaseOptions -preset);
    `batches`: the monitor's batch means (5, as the validation campaign: each batch at least
    five integrated autocorrelation times). Each invocation logs to its own
    log.lsfbDemFoam[.k]."""
    import os
    st = steady_answer(case)
    if st and st.get("status") == ["converged"]:
        return
    ts = time_folders(case)
    start = ts[-1] if ts else 0.0
    if start >= maxTime - 1e-9:
        return
    opts = f"-flowRate {Q:g} -threads {threads} -endTime {maxTime:g}"
    if preset:
        opts += f" -preset {preset}"
    shell(f"foamDictionary system/controlDict -entry functions/bedStatistics/batches "
          f"-add {batches} > /dev/null && lsfbCaseOptions {opts}", case, "log.lsfbCaseOptions", who)
    print(f"{case}: running from t = {start:g} s (at most {maxTime:g} s) ...", flush=True)
    n = sum(1 for f in os.listdir(case) if f.startswith("log.lsfbDemFoam"))
    shell("lsfbDemFoam", case, "log.lsfbDemFoam" if n == 0 else f"log.lsfbDemFoam.{n}", who)


STEADY_FIELDS = ["eps_slope", "eps_slope_se", "eps_height", "eps_height_se", "dP_Pa", "dP_se",
                 "dP_eq35", "t_onset", "t_end", "wall_s", "status"]


def steady_row(case):
    """The monitor's answer of a case as the STEADY_FIELDS of a results row (None: no answer)."""
    st = steady_answer(case)
    if st is None:
        return None
    wall, _ = solver_wall_time(case)
    ts = time_folders(case)
    get = lambda k, i: float(st[k][i]) if k in st else float("nan")  # noqa: E731
    return dict(eps_slope=get("epsSlope", 0), eps_slope_se=get("epsSlope", 1),
                eps_height=get("epsHeight", 0), eps_height_se=get("epsHeight", 1),
                dP_Pa=get("dP", 0), dP_se=get("dP", 1),
                dP_eq35=float(st["dPeq35"][0]) if "dPeq35" in st else float("nan"),
                t_onset=float(st["onset"][0]), t_end=ts[-1] if ts else 0.0,
                wall_s=round(wall, 1), status=" ".join(st["status"]))


def campaign_point(bed, Q):
    """The validation campaign's converged point of `bed` at flow rate Q [L/min] with Rong drag
    and lift at the fast preset that started from the packed bed or from it stretched to
    R-Z's porosity ('expanded ...'; the start does not change the answer: 75 L/min, within
    0.0001, validation/costOfAccuracy/results/README.md), as the STEADY_FIELDS of a results
    row plus `source` and `start`; None if the campaign has none.  Such a point is the
    reference run of the studies that vary one thing on the paper's bed (mesh, size
    distribution): the same tutorial, packed bed (tutorial_packed_bed), mesh (lsfbColumnMesh
    as shipped) and monitor (5 batch means, 2 s at least), so it is not run twice."""
    import csv
    import os
    top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    path = os.path.join(top, "validation", f"{bed}Bed", "results", "summary.csv")
    if not os.path.isfile(path):
        return None
    for c in csv.DictReader(open(path)):
        if (c["bed"], c["drag"], c["preset"], c["status"]) == (bed, "Rong", "fast", "converged") \
                and (c["start"] == "packed" or c["start"].startswith("expanded")) \
                and float(c["flowRate_Lpm"]) == Q:
            r = {k: c[k] for k in STEADY_FIELDS if k in c}
            r.update(t_onset=c["t_steady"], source=f"validation/{bed}Bed campaign",
                     start=c["start"])
            return r
    return None


def write_result_row(path, fields, keys, new):
    """Put row `new` into the CSV at path (columns `fields`), replacing the row with the same
    values of `keys`; rows sorted by the keys.  Columns the file has beyond `fields` (a newer
    version of the study added them) are kept, after `fields`: a study still running with
    the older columns writes its row without losing theirs."""
    import csv
    import os
    rows = list(csv.DictReader(open(path))) if os.path.isfile(path) else []
    if rows:
        fields = list(fields) + [k for k in rows[0] if k not in fields]

    def key(r):
        return tuple(float(r[k]) if k.endswith("_Lpm") else r[k] for k in keys)
    rows = [r for r in rows if key(r) != key(new)] + [{k: new.get(k, "") for k in fields}]
    rows.sort(key=key)
    # written beside and renamed: a study that fails while writing leaves the former table
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def pack_value(path, key):
    """The value (a string) of `key` in a demPackBed input file."""
    for line in open(path):
        w = line.split("#")[0].split()
        if w and w[0] == key:
            return w[1]
    raise SystemExit(f"{path} has no '{key}'")


def packed_bed(folder, text, who="study"):
    """A packed bed made once in `folder` from the demPackBed input `text` (as pack_input
    writes it: output packedBed.restart.tmp, renamed when complete). Returns the restart's
    path; an existing one is kept."""
    import os
    out = os.path.join(folder, "packedBed.restart")
    if os.path.isfile(out):
        return out
    os.makedirs(folder, exist_ok=True)
    open(os.path.join(folder, "packBed"), "w").write(text)
    print(f"packing a bed in {folder} ...", flush=True)
    shell("demPackBed packBed", folder, "log.demPackBed", who)
    os.replace(os.path.join(folder, "packedBed.restart.tmp"), out)
    return out


def tutorial_packed_bed(folder, bed, threads, who="study"):
    """The packed bed of tutorials/<bed>Bed as shipped (its count, the 1.10 m column), made
    once in `folder`."""
    import os
    top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    tpl = os.path.join(top, "tutorials", f"{bed}Bed", "constant", "packBed")
    return packed_bed(folder, pack_input(tpl, int(pack_value(tpl, "count")), 1.10, threads), who)


def expanded_tutorial_bed(folder, bed, Q, packed, threads, who="study", drag="Rong", text=None):
    """The validation campaign's expanded start for one point of a study on the tutorial's bed:
    its packed bed `packed` (tutorial_packed_bed; or the bed of the demPackBed input `text`)
    stretched along the axis, at rest, to the solid fraction at which `drag` carries a
    homogeneous bed of the tutorial's particles at Q [L/min], made once in `folder`.  Returns
    (restart, 'expanded <solid fraction>'), or (packed, 'packed') where that solid fraction
    is denser than the packed bed to its top."""
    import os
    phi = 1 - homogeneous_porosity(bed, drag, Q, who)
    if text is None:
        top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        tpl = os.path.join(top, "tutorials", f"{bed}Bed", "constant", "packBed")
        text = pack_input(tpl, int(pack_value(tpl, "count")), 1.10, threads)
    e = expanded_packed_bed(folder, text, packed, phi,
                            f"1 - {drag}'s homogeneous porosity at {Q:g} L/min", who)
    if e is None:
        print(f"  {bed} Q{Q:g}: the homogeneous bed (solid fraction {phi:.3f}) is denser than "
              "the packed bed to its top: the run starts from the packed bed", flush=True)
        return packed, "packed"
    return e, f"expanded {phi:.3f}"


# simulated seconds at most of a study's run on the paper's beds: the alginate campaign's points
# needed up to 47 s (a wall-side circulation forms at ~17-25 s, and no window starts before 15 s)
MAX_TIME = {"alumina": 30.0, "alginate": 50.0}


def max_times(arg, who="study", defaults=None):
    """The -maxTime of a study per bed: None gives the defaults (MAX_TIME), one number is
    every bed's, 'alumina:30/alginate:50' sets each named bed."""
    out = dict(defaults or MAX_TIME)
    if not arg:
        return out
    try:
        return {b: float(arg) for b in out}
    except ValueError:
        pass
    for part in str(arg).split("/"):
        b, _, t = part.partition(":")
        if b not in out:
            raise SystemExit(f"{who}: -maxTime '{part}': unknown bed '{b}' "
                             f"(valid: {', '.join(out)})")
        try:
            out[b] = float(t)
        except ValueError:
            raise SystemExit(f"{who}: -maxTime '{part}': expected bed:seconds")
    return out


def copy_tutorial(tutorial, case):
    """A fresh case from a tutorial: its set-up without results, mesh or packed bed."""
    import shutil
    shutil.copytree(tutorial, case, ignore=shutil.ignore_patterns(
        "[0-9].[0-9]*", "[1-9]*", "processor*", "VTK", "postProcessing", "log.*", "polyMesh",
        "packedBed.restart", ".continuedFrom"))


_HOMOGENEOUS = {}   # (bed, drag, flow rates) -> porosities: a report asks for each line twice


def homogeneous_porosities(bed, drag, Qs, who="study"):
    """The porosities at which the drag law carries a homogeneous bed of the tutorial's
    particles at the flow rates Qs [L/min] (lsfbDragMap -homogeneousBed: the solver's own drag
    classes; the fluid of the tutorial's transportProperties): the law's own Richardson-Zaki
    line, which a homogeneous simulated bed follows."""
    import os
    import subprocess
    import lsfbRichardsonZaki as rz
    from lsfbFoamIO import foam_entry
    key = (bed, drag, tuple(float(q) for q in Qs))
    if key in _HOMOGENEOUS:
        return list(_HOMOGENEOUS[key])
    top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    tut = os.path.join(top, "tutorials", f"{bed}Bed")
    tpl = os.path.join(tut, "constant", "packBed")
    d, rhoP = pack_value(tpl, "particleDiameter"), pack_value(tpl, "density")
    rho = float(foam_entry(tut, "constant/transportProperties", "rho"))
    mu = rho * float(foam_entry(tut, "constant/transportProperties", "nu"))
    law = f"{drag}:paper" if drag == "Gidaspow" else drag
    U = " ".join(f"{rz.superficial_velocity(q):.9g}" for q in Qs)
    out = subprocess.run(
        ["bash", "-c", f". {top}/etc/bashrc > /dev/null 2>&1 && lsfbDragMap -homogeneousBed "
         f"'{d} {rhoP}' -U '{U}' -rhoF {rho:.9g} -mu {mu:.9g} -laws {law}"],
        capture_output=True, text=True)
    try:
        eps = [float(ln.split(",")[2]) for ln in out.stdout.strip().splitlines()[1:]]
        assert len(eps) == len(Qs)
    except (IndexError, ValueError, AssertionError):
        raise SystemExit(f"{who}: lsfbDragMap -homogeneousBed failed:\n{out.stdout}{out.stderr}")
    _HOMOGENEOUS[key] = tuple(eps)
    return eps


def homogeneous_porosity(bed, drag, Q, who="study"):
    """homogeneous_porosities at one flow rate, which must hold a bed (0 < eps < 1)."""
    eps = homogeneous_porosities(bed, drag, [Q], who)[0]
    if not 0 < eps < 1:
        raise SystemExit(f"{who}: {drag} at {Q:g} L/min holds no homogeneous bed of the "
                         f"{bed} particles (lsfbDragMap -homogeneousBed gives {eps:g})")
    return eps


def expanded_packed_bed(folder, text, packed, phi, why, who="study"):
    """A packed bed (demPackBed input `text`, as pack_input writes it, and its restart
    `packed`) stretched along the axis, at rest, to the mean solid fraction phi (demPackBed
    expandFrom, src/dem/README.md), made once in `folder`; `why` says in its input where phi
    comes from.  Returns the restart's path, or None where phi is denser than the packed bed
    to its top (the caller then starts from the packed bed)."""
    import os
    text += (f"expandFrom       {os.path.abspath(packed)}   # expanded start ({who})\n"
             f"expandSolidFraction {phi:.6f}   # {why}\n")
    try:
        return packed_bed(folder, text, who)
    except SystemExit:
        log = os.path.join(folder, "log.demPackBed")
        if "is not denser than that" not in (open(log).read() if os.path.isfile(log) else ""):
            raise
        return None
