"""Minimal reader of ASCII OpenFOAM internal fields (uniform or nonuniform scalar/vector lists)."""
import re


def read_internal(path, ncells=None):
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(', text)
    if m is None:
        u = re.search(r'internalField\s+uniform\s+([^;]+);', text).group(1).strip()
        if u.startswith('('):
            v = tuple(float(x) for x in u.strip('()').split())
        else:
            v = float(u)
        return [v] * (ncells or 1)
    n = int(m.group(2))
    body = text[m.end():]
    if m.group(1) == 'scalar':
        vals = [float(x) for x in body.split(')')[0].split()]
    else:
        vals = [tuple(float(x) for x in v.split()) for v in re.findall(r'\(([^()]*)\)', body)[:n]]
    assert len(vals) == n, (path, len(vals), n)
    return vals


def log_values(log, key):
    """Every float after `key` in the solver log, in order."""
    out = []
    for line in open(log):
        i = line.find(key)
        if i >= 0:
            out.append(float(line[i + len(key):].split()[0]))
    return out


def patch_values(path, name):
    """The nonuniform `value` list of patch `name` (scalars or vectors) in a written field."""
    text = open(path).read()
    block = text[text.index("boundaryField"):]
    block = block[re.search(r"\b%s\b\s*\{" % name, block).end():]
    m = re.search(r"value\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", block)
    n = int(m.group(2))
    if m.group(1) == "scalar":
        return [float(x) for x in block[m.end():].split(")")[0].split()][:n]
    return [tuple(float(x) for x in v.split()) for v in re.findall(r"\(([^()]*)\)", block[m.end():])[:n]]


def wall_cells(case, patch="walls"):
    """The cells next to the faces of `patch`, in face order."""
    b = open(f"{case}/constant/polyMesh/boundary").read()
    m = re.search(patch + r"\s*\{[^}]*nFaces\s+(\d+);[^}]*startFace\s+(\d+);", b)
    n, start = int(m.group(1)), int(m.group(2))
    owner = open(f"{case}/constant/polyMesh/owner").read()
    owner = owner[owner.index("(", owner.index("FoamFile") + 1 + owner[owner.index("FoamFile"):].index("}")) + 1:]
    cells = [int(x) for x in owner.split(")")[0].split()]
    return cells[start:start + n]
