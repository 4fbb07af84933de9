"""Small readers for OpenFOAM ASCII files, for lsfbDemFoam's scripts and tests
(no paraFoam, no PyFoam: /usr/bin/python3 with numpy only)."""
import os
import re

import numpy as np


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def _parse_list(body, start):
    """Parse 'N ( ... )' starting at index start of body; returns (array, end)."""
    m = re.compile(r"\s*(\d+)\s*\(").match(body, start)
    if not m:
        raise ValueError("no list at position %d" % start)
    n = int(m.group(1))
    depth, i = 1, m.end()
    j = i
    while depth:
        c = body[j]
        depth += (c == "(") - (c == ")")
        j += 1
    inner = body[i:j - 1].replace("(", " ").replace(")", " ")
    values = np.array(inner.split(), dtype=float)
    if n and values.size % n == 0 and values.size // n > 1:
        values = values.reshape(n, values.size // n)
    return values, j


def read_internal_field(path):
    """internalField of a vol field file: uniform value or the nonuniform list."""
    with open(path) as f:
        body = _strip_comments(f.read())
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>", body)
    if m:
        return _parse_list(body, m.end())[0]
    m = re.search(r"internalField\s+uniform\s+([^;]+);", body)
    if m:
        v = m.group(1).strip().strip("()").split()
        return np.array(v, dtype=float)
    raise ValueError(f"{path}: no internalField")


def read_label_list(path):
    """owner/neighbour/cellDist style files: a plain list of numbers."""
    with open(path) as f:
        body = _strip_comments(f.read())
    body = body[body.index("}", body.index("FoamFile")) + 1:] if "FoamFile" in body else body
    m = re.search(r"\d+\s*\(", body)
    return _parse_list(body, m.start())[0].astype(int)


def read_boundary(path):
    """constant/polyMesh/boundary: {patch: (type, nFaces, startFace)}."""
    with open(path) as f:
        body = _strip_comments(f.read())
    body = body[body.index("}", body.index("FoamFile")) + 1:]
    out = {}
    for m in re.finditer(r"(\w+)\s*\{([^}]*)\}", body):
        d = dict(re.findall(r"(\w+)\s+([^;]+);", m.group(2)))
        out[m.group(1)] = (d.get("type"), int(d["nFaces"]), int(d["startFace"]))
    return out


def time_dirs(case):
    """[(t, name)] of the time folders of a case, sorted by t."""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            out.append((t, d))
    return sorted(out)


def read_pvd(path):
    """[(t, file)] of a ParaView collection (.pvd)."""
    import xml.etree.ElementTree as ET
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    return [(float(e.get("timestep")), os.path.join(base, e.get("file")))
            for e in root.iter("DataSet")]


def read_vtp(path, arrays=("diameter",)):
    """Points and the named point arrays of a .vtp (python3-vtk9)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    if out.GetNumberOfPoints() == 0:
        return np.zeros((0, 3)), [np.zeros(0) for _ in arrays]
    x = vtk_to_numpy(out.GetPoints().GetData())
    pd = out.GetPointData()
    vals = []
    for name in arrays:
        arr = pd.GetArray(name)
        if arr is None:
            raise ValueError(f"{path}: no '{name}' point array")
        vals.append(vtk_to_numpy(arr))
    return x, vals


def cell_geometry(case, time_name):
    """Cell centres and volumes (written once by postProcess into time_name)."""
    import subprocess
    cfile = os.path.join(case, time_name, "C")
    vfile = os.path.join(case, time_name, "V")
    for f, func in ((cfile, "writeCellCentres"), (vfile, "writeCellVolumes")):
        if not os.path.isfile(f):
            subprocess.run(["postProcess", "-case", case, "-func", func, "-time", time_name],
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    return read_internal_field(cfile), read_internal_field(vfile)


def read_time_series(case, name, file_name):
    """A function object's (or the solver's) time series over restarts:
    postProcessing/<name>/<startTime>/<file_name>, each folder's rows up to
    the next folder's start time (a rerun from an earlier write repeats what
    followed it).  Returns (columns, array); the columns are the names of the
    last header line that starts with '# time'.  A folder written by an older
    solver with fewer columns gets NaN in the columns it lacks."""
    base = os.path.join(case, "postProcessing", name)
    folders = []
    for d in os.listdir(base) if os.path.isdir(base) else []:
        try:
            folders.append((float(d), os.path.join(base, d, file_name)))
        except ValueError:
            continue
    folders = sorted(f for f in folders if os.path.isfile(f[1]))
    if not folders:
        raise FileNotFoundError(f"no {base}/<time>/{file_name}")
    columns, rows = None, []
    for k, (start, path) in enumerate(folders):
        end = folders[k + 1][0] if k + 1 < len(folders) else float("inf")
        for line in open(path):
            if line.startswith("# time"):
                columns = line[1:].split()
            elif line.strip() and not line.startswith("#"):
                v = [float(x) for x in line.split()]
                if v[0] <= end + 1e-9:
                    rows.append(v)
    width = max(len(columns), max((len(r) for r in rows), default=0))
    return columns, np.array([r + [float("nan")] * (width - len(r)) for r in rows])


def read_run_statistics(case):
    """The solver's per-coupling-step statistics
    (postProcessing/lsfbDemFoam/<startTime>/run.dat) as a dict of arrays by
    column name: time, particles, particleMass(kg), bedHeight(m), epsMin,
    epsMax, contErrLocal, contErrCumulative, wallDEM(s), wallCoupling(s),
    wallCFD(s), ghosts, migrated, rssMaxRank(MB), rssTotal(MB), and since 2026-12
    heapInUseMaxRank(MB), demHeldMaxRank(MB), peakOverlapRatio (the deepest contact of the
    step over the diameter) and kineticEnergy(J) of the particles, and since 2026-12-18
    neighbourRebuilds (the DEM's list rebuilds since the run's start) and contacts (its
    particle-particle contacts now); NaN in the rows of an older solver."""
    columns, d = read_time_series(case, "lsfbDemFoam", "run.dat")
    return {c: d[:, k] for k, c in enumerate(columns)}


def case_value(case, dict_path, key):
    """A scalar entry 'key value;' (or 'key [dims] value;') from a case dictionary."""
    p = os.path.join(case, dict_path)
    if not os.path.isfile(p):
        return None
    txt = open(p).read()
    m = re.search(rf"^\s*{key}\s+(?:\[[^\]]*\]\s*)?([-+0-9.eE]+)\s*;", txt, re.M)
    return float(m.group(1)) if m else None


def case_floor(case):
    """The particle floor of a case, as the solver found it (the header of its run.dat:
    the plane wall named 'floating', or demProperties' bedBase), else as the solver would
    find it from demProperties (bedBase, else the plane wall named 'floating'), else None."""
    stats = os.path.join(case, "postProcessing", "lsfbDemFoam")
    def start(name):
        try:
            return float(name)
        except ValueError:
            return None
    starts = [d for d in (os.listdir(stats) if os.path.isdir(stats) else []) if start(d) is not None]
    for d in sorted(starts, key=lambda x: -start(x)):
        f = os.path.join(stats, d, "run.dat")
        if os.path.isfile(f):
            for line in open(f):
                if line.startswith("# bed base"):
                    return float(line.split()[3])
                if not line.startswith("#"):
                    break
    base = case_value(case, "constant/demProperties", "bedBase")
    if base is not None:
        return base
    p = os.path.join(case, "constant", "demProperties")
    if os.path.isfile(p):
        m = re.search(r"floating\s*\{[^}]*?point\s*\(\s*[-+0-9.eE]+\s+[-+0-9.eE]+\s+([-+0-9.eE]+)\s*\)",
                      open(p).read(), re.S)
        if m:
            return float(m.group(1))
    return None


def foam_entry(case, dict_path, entry):
    """An entry's value as OpenFOAM reads it (foamDictionary -value: #include, #eval
    and macros expanded), as text; the scripts read a case's values with this instead
    of restating them."""
    import subprocess
    out = subprocess.run(["foamDictionary", os.path.join(case, dict_path), "-entry", entry, "-value"],
                         capture_output=True, text=True)
    if out.returncode != 0 or not out.stdout.strip():
        raise KeyError(f"{os.path.join(case, dict_path)}: no entry '{entry}'")
    return out.stdout.strip().rstrip(";").strip()
