"""What the silo benchmarks share (bench/beverloo.sh, bench/janssen.sh): the
materials and the fill of scenarios/silo_discharge.toml (narrower sizes, for a
longer step), scenario text blocks, running gfem, and reading its tables."""
import csv
import math
import os
import subprocess
import sys

ORE_DENSITY = 2500.0        # kg/m3
WALL_FRICTION = 0.4         # ore-steel Coulomb friction, mu_w
GRAVITY = 9.81              # m/s2
RADIUS_MEDIAN = 0.004       # m, lognormal fill
RADIUS_LOG_STD = 0.15
RADIUS_MIN = 0.003          # m: dt = 2e-5 s is 0.17 of its Rayleigh step (E 5e7 Pa)
RADIUS_MAX = 0.0055
WALL_THICKNESS = 0.001      # m: the contact surfaces 0.5 mm off the STL mid-surfaces
DT = 2e-5                   # s


def header(end_time, probe_every, wall_loads):
    loads = "\n[output]\nwall_loads = true\n" if wall_loads else ""
    return f"""# Written by bench/silo (bench/beverloo.sh, bench/janssen.sh): do not edit.
[run]
dt = {DT}
end_time = {end_time}
gravity = [0.0, 0.0, -{GRAVITY}]
probe_every = {probe_every}
{loads}
[[material]]
name = "ore"
young = 5e7
poisson = 0.3
density = {ORE_DENSITY}

[[material]]
name = "steel"
young = 2e11
poisson = 0.29
density = 7860.0

[[interaction]]
materials = ["ore", "ore"]
normal = "hertz"
restitution = 0.5
friction = 0.5
rolling_model = "constant_torque"
rolling_friction = 0.05

[[interaction]]
materials = ["ore", "steel"]
normal = "hertz"
restitution = 0.5
friction = {WALL_FRICTION}
"""


def cylinder_pack(radius, z0, height, volume_fraction=0.3, seed=2026):
    return f"""
[[sphere_pack]]
material = "ore"
region = "cylinder"
base = [0.0, 0.0, {z0}]
axis = [0.0, 0.0, 1.0]
region_radius = {radius}
height = {height}
radius_distribution = "lognormal"
radius_median = {RADIUS_MEDIAN}
radius_log_std = {RADIUS_LOG_STD}
radius_min = {RADIUS_MIN}
radius_max = {RADIUS_MAX}
volume_fraction = {volume_fraction}
gap = 0.0002
seed = {seed}
"""


def stl_wall(name, file, motion=None):
    text = f"""
[[shell_mesh]]
name = "{name}"
shape = "file"
file = "{file}"
material = "steel"
thickness = {WALL_THICKNESS}
rigid = true
"""
    return text + (f"motion = {motion}\n" if motion else "")


def mean_number_diameter():
    """The number-weighted mean diameter of the truncated lognormal (m), by quadrature."""
    steps, total, weight = 4000, 0.0, 0.0
    lo, hi = math.log(RADIUS_MIN), math.log(RADIUS_MAX)
    for i in range(steps):
        x = lo + (hi - lo) * (i + 0.5) / steps
        p = math.exp(-0.5 * ((x - math.log(RADIUS_MEDIAN)) / RADIUS_LOG_STD) ** 2)
        total += p * 2.0 * math.exp(x)
        weight += p
    return total / weight


def run_gfem(gfem, scenario, out, until=None, checkpoint_every=None, restart=None):
    """One run on one thread at low priority; its stdout's last lines, or exit 3 naming the run."""
    command = ["nice", "-n", "10", gfem, "run", scenario, "--out", out, "--threads", "1"]
    if until is not None:
        command += ["--until", repr(until)]
    if checkpoint_every is not None:
        command += ["--checkpoint-every", repr(checkpoint_every)]
    if restart is not None:
        command += ["--restart", restart]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.stderr.write(result.stdout[-2000:] + result.stderr[-4000:])
        sys.exit(f"gfem failed (exit {result.returncode}): {' '.join(command)}")
    done = [line for line in result.stdout.splitlines() if line.startswith("done ")]
    return done[-1] if done else ""


def read_table(path):
    """A CSV file as a list of dicts of floats."""
    with open(path) as f:
        return [{k: float(v) for k, v in row.items() if v not in ("", None)} for row in csv.DictReader(f)]


def sphere_mass(radius):
    return ORE_DENSITY * 4.0 / 3.0 * math.pi * radius ** 3


def free_surface_height(spheres, inside_radius, cell=0.02):
    """The bed's mean free-surface height (m): the highest sphere top (z + r) in
    each square cell of `cell` m whose centre lies within `inside_radius` of the
    axis, averaged over the cells."""
    tops = {}
    for s in spheres:
        key = (math.floor(s["x"] / cell), math.floor(s["y"] / cell))
        tops[key] = max(tops.get(key, -1e9), s["z"] + s["radius"])
    kept = [top for (i, j), top in tops.items()
            if math.hypot((i + 0.5) * cell, (j + 0.5) * cell) <= inside_radius]
    return sum(kept) / len(kept)


def volume_between(sphere, z0, z1):
    """The volume (m3) of a sphere between the planes z = z0 and z = z1 (cap formula)."""
    r, z = sphere["radius"], sphere["z"]

    def below(h):  # the volume of the sphere below height h
        depth = min(max(h - (z - r), 0.0), 2.0 * r)
        return math.pi * depth * depth * (3.0 * r - depth) / 3.0
    return below(z1) - below(z0)


def solid_fraction(spheres, z0, z1, area):
    """The spheres' volume between two heights over the slab's volume area (z1 - z0)."""
    return sum(volume_between(s, z0, z1) for s in spheres) / (area * (z1 - z0))
