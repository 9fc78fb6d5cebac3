"""Beverloo: the discharge rate of a flat-bottomed cylindrical silo through a
circular outlet against W = C rho_b sqrt(g) (D - k d)^(5/2) (Beverloo, Leniger
& van de Velde 1961; C about 0.58, k about 1.5, Nedderman 1992 gives C 0.55-0.65
and k 1-3). Driven by bench/beverloo.sh, which documents what is measured."""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import common  # noqa: E402
import stl     # noqa: E402

SILO_RADIUS = 0.13         # m, the wall's inner contact face (32 mean diameters across)
SIDES = 64                 # of the wall's and the outlet's polygons
BED_HEIGHT = 0.11          # m, settled (a pack at volume fraction 0.3 settles to about 0.6)
WALL_HEIGHT = 0.26         # m
T_OPEN = 0.25              # s: the gate starts to slide away
GATE_SPEED = 1.0           # m/s
FLOW_DELAY = 0.1           # s after the gate clears the outlet before the fit window
WINDOW = 0.25              # s fitted
OUTLETS = (5.0, 6.5, 8.0)  # D / d
C_RANGE, K_RANGE, K_FIXED = (0.5, 0.7), (1.0, 3.0), 1.5


def scenario(folder, outlet):
    """Write the scenario and its STL walls for an outlet of diameter `outlet` (m)."""
    t = common.WALL_THICKNESS
    wall_r = stl.vertex_radius_for_apothem(SILO_RADIUS + t / 2, SIDES)
    stl.write_stl(os.path.join(folder, "wall.stl"), "wall", stl.cylinder_band(wall_r, SIDES, 0, SIDES, -t, WALL_HEIGHT))
    # The hole's edge line at D/2 + t/2 (polygon of equal area): a sphere clears
    # it by its radius plus the half thickness, as a knife-edge hole of diameter D.
    hole_r = stl.vertex_radius_for_area(outlet / 2 + t / 2, SIDES)
    stl.write_stl(os.path.join(folder, "floor.stl"), "floor", stl.annulus(hole_r, 1.15 * wall_r, SIDES, -t / 2))
    gate = outlet + 0.02
    opening = gate / GATE_SPEED
    end = T_OPEN + opening + FLOW_DELAY + WINDOW
    pack_height = BED_HEIGHT * 0.6 / 0.3
    text = common.header(round(end, 4), 0.005, wall_loads=False)
    text += common.cylinder_pack(SILO_RADIUS - 0.0003, 0.0, round(pack_height, 4))
    text += common.stl_wall("wall", "wall.stl") + common.stl_wall("floor", "floor.stl")
    motion = (f'{{ kind = "translate", velocity = [{GATE_SPEED}, 0.0, 0.0], '
              f'start = {T_OPEN}, stop = {round(T_OPEN + opening, 5)} }}')
    text += f"""
[[shell_mesh]]
name = "gate"
shape = "plate"
corner = [{-gate / 2}, {-gate / 2}, {-1.5 * t}]
edge_a = [{gate}, 0.0, 0.0]
edge_b = [0.0, {gate}, 0.0]
facets = "triangles"
material = "steel"
thickness = {t}
rigid = true
motion = {motion}

[[plane]]
material = "steel"
point = [0.0, 0.0, -0.3]
normal = [0.0, 0.0, 1.0]

[[region]]
name = "silo"
min = [-0.2, -0.2, -0.02]
max = [0.2, 0.2, 1.0]

[[region]]
name = "discharged"
min = [-5.0, -5.0, -0.31]
max = [5.0, 5.0, -0.02]
"""
    path = os.path.join(folder, "silo.toml")
    with open(path, "w") as f:
        f.write(text)
    return path, T_OPEN + opening + FLOW_DELAY, end


def slope(points):
    """Least-squares slope and intercept of (x, y) points."""
    n = len(points)
    mx, my = sum(p[0] for p in points) / n, sum(p[1] for p in points) / n
    sxx = sum((p[0] - mx) ** 2 for p in points)
    s = sum((p[0] - mx) * (p[1] - my) for p in points) / sxx
    return s, my - s * mx


def bulk_density(spheres, d):
    """rho_b of the settled bed: the spheres' volume (cut by caps) between the
    floor and one mean diameter below the mean free surface, over that slab."""
    surface = common.free_surface_height(spheres, 0.8 * SILO_RADIUS)
    area = SIDES * SILO_RADIUS ** 2 * math.tan(math.pi / SIDES)
    return common.ORE_DENSITY * common.solid_fraction(spheres, 0.0, surface - d, area), surface


def measure(gfem, folder, ratio, d):
    outlet = ratio * d
    os.makedirs(folder, exist_ok=True)
    path, fit_from, end = scenario(folder, outlet)
    out = os.path.join(folder, "out")
    common.run_gfem(gfem, path, out, until=T_OPEN, checkpoint_every=T_OPEN)
    settled = common.read_table(os.path.join(out, "particles.csv"))
    os.replace(os.path.join(out, "particles.csv"), os.path.join(folder, "settled.csv"))
    done = common.run_gfem(gfem, path, out, restart=os.path.join(out, "checkpoint.gfem"))
    rows = [r for r in common.read_table(os.path.join(out, "series.csv")) if r["t"] >= fit_from - 1e-9]
    final = common.read_table(os.path.join(out, "particles.csv"))
    gone = [s for s in final if s["z"] < -0.02]
    mean_mass = sum(common.sphere_mass(s["radius"]) for s in gone) / len(gone)
    rate, _ = slope([(r["t"], r["in_discharged"]) for r in rows])
    half = len(rows) // 2
    early, _ = slope([(r["t"], r["in_discharged"]) for r in rows[:half]])
    late, _ = slope([(r["t"], r["in_discharged"]) for r in rows[half:]])
    rho_b, surface = bulk_density(settled, d)
    return {"ratio": ratio, "D": outlet, "W": rate * mean_mass, "rho_b": rho_b, "surface": surface,
            "steady": late / early, "count": len(gone), "spheres": len(settled), "done": done}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--gfem", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--quick", action="store_true", help="the middle outlet alone; C only")
    args = parser.parse_args()
    d = common.mean_number_diameter()
    g = common.GRAVITY
    ratios = (6.5,) if args.quick else OUTLETS
    results = [measure(args.gfem, os.path.join(args.work, f"D{r}"), r, d) for r in ratios]
    for r in results:
        print(f"D/d {r['ratio']}: {r['done']}")
    print(f"d = {d * 1e3:.2f} mm (number-weighted mean diameter); silo diameter {2e3 * SILO_RADIUS:.0f} mm")
    print("| D/d | D (mm) | wall gap / D | spheres | surface (mm) | rho_b (kg/m3) | W (kg/s) | late/early rate | C (k = 1.5) |")
    print("|---|---|---|---|---|---|---|---|---|")
    ok = True
    for r in results:
        c = r["W"] / (r["rho_b"] * math.sqrt(g) * (r["D"] - K_FIXED * d) ** 2.5)
        ok &= C_RANGE[0] <= c <= C_RANGE[1]
        print(f"| {r['ratio']} | {r['D'] * 1e3:.1f} | {(SILO_RADIUS - r['D'] / 2) / r['D']:.2f} | {r['spheres']} | "
              f"{r['surface'] * 1e3:.1f} | {r['rho_b']:.0f} | {r['W']:.4f} | {r['steady']:.3f} | {c:.3f} |")
    if len(results) >= 2:
        rho_b = sum(r["rho_b"] for r in results) / len(results)
        s, b = slope([(r["D"], r["W"] ** 0.4) for r in results])
        c_fit = s ** 2.5 / (rho_b * math.sqrt(g))
        k_fit = -b / (s * d)
        ok &= C_RANGE[0] <= c_fit <= C_RANGE[1] and K_RANGE[0] <= k_fit <= K_RANGE[1]
        print(f"fit W^(2/5) = s (D - k d): C = {c_fit:.3f}, k = {k_fit:.2f} (k d = {k_fit * d * 1e3:.1f} mm), "
              f"with the mean rho_b {rho_b:.0f} kg/m3")
    print(f"tolerance: C in {C_RANGE}, fitted k in {K_RANGE}: {'PASS' if ok else 'FAIL'}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
