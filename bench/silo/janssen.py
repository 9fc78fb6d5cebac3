"""Janssen: the wall stresses of a filled cylindrical silo at rest against
sigma_v(z) = rho_b g D / (4 mu_w K) (1 - exp(-4 mu_w K z / D)) and
sigma_h = K sigma_v (Janssen 1895; Nedderman 1992, ch. 3). Driven by
bench/janssen.sh, which documents what is measured."""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import common  # noqa: E402
import stl     # noqa: E402

SILO_RADIUS = 0.06        # m, the wall's inner contact face: D = 120 mm, 15 mean diameters
SIDES = 64                # 16 per quarter-ring
BAND = 0.045              # m, the height of a ring
END_TIME = 0.9            # s: the pack falls and settles by 0.6 s, the floor drops, the bed rests
FLOOR_DROP = (0.6, 0.65, 0.02)  # s, s, m/s: the floor sinks 1 mm, so that the fill slides down the wall
AVERAGE = 0.1             # s: the loads averaged over the run's last rows
PROFILE_TOLERANCE = 0.25  # rms relative deviation of sigma_h from K sigma_v(z), rings under the surface
FLOOR_TOLERANCE = 0.20    # relative deviation of the floor's load from Janssen's
BALANCE_TOLERANCE = 0.02  # floor + walls against the fill's weight


def ring_name(ring, quarter):
    return f"ring{ring}_q{quarter}"


def scenario(folder, bed_height):
    """Write the scenario and the walls' STL files; return its path and the number of rings."""
    t = common.WALL_THICKNESS
    wall_r = stl.vertex_radius_for_apothem(SILO_RADIUS + t / 2, SIDES)
    pack_height = 2.0 * bed_height                 # volume fraction 0.3 settles to about 0.6
    rings = int(0.9 * bed_height / BAND)           # the rings stay under the free surface
    text = common.header(END_TIME, 0.005, wall_loads=True)
    text += common.cylinder_pack(SILO_RADIUS - 0.0003, 0.0, round(pack_height, 4))
    quarter = SIDES // 4
    for ring in range(rings):
        for q in range(4):
            name = ring_name(ring, q)
            band = stl.cylinder_band(wall_r, SIDES, q * quarter, (q + 1) * quarter, ring * BAND, (ring + 1) * BAND)
            stl.write_stl(os.path.join(folder, name + ".stl"), name, band)
            text += common.stl_wall(name, name + ".stl")
    top = stl.cylinder_band(wall_r, SIDES, 0, SIDES, rings * BAND, pack_height + 0.05)
    stl.write_stl(os.path.join(folder, "wall_top.stl"), "wall_top", top)
    text += common.stl_wall("wall_top", "wall_top.stl")
    # Wall friction holds the fill (Janssen) only where the fill has slid down
    # the wall: a bed that came to rest by falling leaves it far from mu_w
    # sigma_h, so the floor sinks a little once the bed has settled.
    start, stop, speed = FLOOR_DROP
    text += f"""
[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
motion = {{ kind = "translate", velocity = [0.0, 0.0, {-speed}], start = {start}, stop = {stop} }}
"""
    path = os.path.join(folder, "silo.toml")
    with open(path, "w") as f:
        f.write(text)
    return path, rings


def averaged_loads(series):
    """Each column of series.csv averaged over its rows of the last AVERAGE seconds."""
    last = series[-1]["t"]
    rows = [r for r in series if r["t"] >= last - AVERAGE - 1e-9]
    return {k: sum(r[k] for r in rows) / len(rows) for k in rows[0]}


def ring_stresses(loads, ring):
    """sigma_h (Pa) of a ring: the sum over its quarters of the contact force along
    the quarter's mean outward normal, over the sum of the quarters' sides' areas
    projected on that normal (for a pressure uniform round the ring, exact); and
    the wall shear tau (Pa): minus the vertical force over the ring's area."""
    quarter = SIDES // 4
    radial, projected, down = 0.0, 0.0, 0.0
    for q in range(4):
        theta = (q + 0.5) * math.pi / 2
        f = [loads[f"{ring_name(ring, q)}_f{c}"] for c in "xyz"]
        radial += f[0] * math.cos(theta) + f[1] * math.sin(theta)
        sides = stl.side_normals_and_widths(SILO_RADIUS, SIDES, q * quarter, (q + 1) * quarter)
        projected += sum(BAND * w * math.cos(angle - theta) for angle, w in sides)
        down -= f[2]
    area = SIDES * BAND * stl.side_normals_and_widths(SILO_RADIUS, SIDES, 0, 1)[0][1]
    return radial / projected, down / area


def janssen_sigma_v(rho_b, mu, k, depth):
    diameter = 2.0 * SILO_RADIUS
    return rho_b * common.GRAVITY * diameter / (4.0 * mu * k) * (1.0 - math.exp(-4.0 * mu * k * depth / diameter))


def analyse(out):
    """The bed, the floor and the rings' stresses of the run in folder `out`."""
    loads = averaged_loads(common.read_table(os.path.join(out, "series.csv")))
    spheres = common.read_table(os.path.join(out, "particles.csv"))
    rings = sum(1 for key in loads if key.startswith("ring") and key.endswith("_q0_fx"))
    d = common.mean_number_diameter()
    area = SIDES * SILO_RADIUS ** 2 * math.tan(math.pi / SIDES)
    surface = common.free_surface_height(spheres, 0.8 * SILO_RADIUS, cell=0.015)
    profile = [(ring, (ring + 0.5) * BAND) + ring_stresses(loads, ring) for ring in range(rings)]
    floor = -loads["plane_0_fz"]
    walls_up = -sum(loads[f"{ring_name(r, q)}_fz"] for r in range(rings) for q in range(4)) - loads["wall_top_fz"]
    return {"spheres": len(spheres), "d": d, "area": area, "surface": surface, "profile": profile,
            "rho_b": common.ORE_DENSITY * common.solid_fraction(spheres, 0.0, surface - d, area),
            "floor": floor, "walls_up": walls_up,
            "weight": sum(common.sphere_mass(s["radius"]) for s in spheres) * common.GRAVITY,
            "mobilised": sum(p[3] for p in profile) / sum(p[2] for p in profile)}


def compare(m):
    """Print the comparison with Janssen; True when within the tolerances."""
    mu_w, mu_m, area, surface, rho_b = common.WALL_FRICTION, m["mobilised"], m["area"], m["surface"], m["rho_b"]
    k = m["profile"][0][2] / (m["floor"] / area)
    print(f"D = {2e3 * SILO_RADIUS:.0f} mm, {m['spheres']} spheres, d = {m['d'] * 1e3:.2f} mm, free surface H = "
          f"{surface * 1e3:.1f} mm, rho_b = {rho_b:.0f} kg/m3, loads averaged over the last {AVERAGE} s")
    print(f"K = sigma_h(deepest ring) / sigma_v(floor) = {k:.3f}; wall friction mu_w = {mu_w}, mobilised "
          f"mu_m = sum(tau) / sum(sigma_h) = {mu_m:.3f}")
    print("| ring | z mid (mm) | depth (mm) | sigma_h (Pa) | K sigma_v, mu_m (Pa) | ratio | K sigma_v, mu_w (Pa) | ratio | tau (Pa) | tau / sigma_h |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    squares, counted, coulomb = 0.0, 0, True
    for ring, z, sigma_h, tau in m["profile"]:
        depth = surface - z
        with_m, with_w = (k * janssen_sigma_v(rho_b, mu, k, depth) for mu in (mu_m, mu_w))
        coulomb &= tau <= mu_w * sigma_h
        if z + BAND / 2 < surface - m["d"]:
            squares += (sigma_h / with_m - 1.0) ** 2
            counted += 1
        print(f"| {ring} | {z * 1e3:.1f} | {depth * 1e3:.1f} | {sigma_h:.1f} | {with_m:.1f} | {sigma_h / with_m:.3f} | "
              f"{with_w:.1f} | {sigma_h / with_w:.3f} | {tau:.1f} | {tau / sigma_h:.3f} |")
    rms = math.sqrt(squares / counted)
    floor, floor_m, floor_w = m["floor"], janssen_sigma_v(rho_b, mu_m, k, surface) * area, janssen_sigma_v(rho_b, mu_w, k, surface) * area
    balance = (floor + m["walls_up"]) / m["weight"]
    print(f"floor load {floor:.2f} N; Janssen's sigma_v(H) x area with mu_m: {floor_m:.2f} N (ratio {floor / floor_m:.3f}), "
          f"with mu_w: {floor_w:.2f} N (ratio {floor / floor_w:.3f}); hydrostatic rho_b g H A = "
          f"{rho_b * common.GRAVITY * surface * area:.2f} N")
    print(f"balance: floor {floor:.2f} N + walls' friction {m['walls_up']:.2f} N = {floor + m['walls_up']:.2f} N against "
          f"the fill's weight {m['weight']:.2f} N (ratio {balance:.4f})")
    ok = (rms <= PROFILE_TOLERANCE and abs(floor / floor_m - 1.0) <= FLOOR_TOLERANCE
          and abs(balance - 1.0) <= BALANCE_TOLERANCE and coulomb)
    print(f"tolerance (with mu_m): sigma_h profile rms {rms:.3f} <= {PROFILE_TOLERANCE} over {counted} rings under the "
          f"surface, floor within {FLOOR_TOLERANCE}, balance within {BALANCE_TOLERANCE}, tau <= mu_w sigma_h on every "
          f"ring ({'yes' if coulomb else 'no'}): {'PASS' if ok else 'FAIL'}")
    return ok


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--gfem", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--quick", action="store_true", help="a bed 1.5 D deep instead of 2.5 D")
    parser.add_argument("--from-run", help="compare the outputs of an earlier run in this folder instead of running")
    args = parser.parse_args()
    out = args.from_run
    if out is None:
        bed = (1.5 if args.quick else 2.5) * 2.0 * SILO_RADIUS
        path, _ = scenario(args.work, bed)
        out = os.path.join(args.work, "out")
        print(common.run_gfem(args.gfem, path, out))
    sys.exit(0 if compare(analyse(out)) else 1)


if __name__ == "__main__":
    main()
