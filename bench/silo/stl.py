"""ASCII STL writers for the silo benchmarks' rigid walls (bench/beverloo.sh,
bench/janssen.sh): polygonal cylinder bands, a floor with a polygonal hole,
a polygonal disc. Coordinates in m; each file holds the wall's mid-surface
(gfem puts the contact surfaces half the wall's thickness either side)."""
import math


def write_stl(path, name, triangles):
    """Write triangles, each three (x, y, z) tuples, as an ASCII STL solid."""
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for a, b, c in triangles:
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write("  facet normal {:.9g} {:.9g} {:.9g}\n    outer loop\n".format(*(x / length for x in n)))
            for p in (a, b, c):
                f.write("      vertex {:.9g} {:.9g} {:.9g}\n".format(*p))
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def vertex_radius_for_apothem(apothem, sides):
    """A regular polygon's vertex radius whose flat sides lie at `apothem` from its centre."""
    return apothem / math.cos(math.pi / sides)


def vertex_radius_for_area(radius, sides):
    """A regular polygon's vertex radius whose area is that of the circle of `radius`
    (n/2 r^2 sin(2 pi / n) = pi radius^2)."""
    return radius * math.sqrt(2.0 * math.pi / (sides * math.sin(2.0 * math.pi / sides)))


def polygon_point(vertex_radius, sides, k, z):
    angle = 2.0 * math.pi * k / sides
    return (vertex_radius * math.cos(angle), vertex_radius * math.sin(angle), z)


def cylinder_band(vertex_radius, sides, first_side, last_side, z0, z1):
    """The sides first_side .. last_side - 1 of a vertical polygonal prism
    between heights z0 and z1 (m), two triangles per side."""
    triangles = []
    for k in range(first_side, last_side):
        a, b = polygon_point(vertex_radius, sides, k, z0), polygon_point(vertex_radius, sides, k + 1, z0)
        c, d = polygon_point(vertex_radius, sides, k + 1, z1), polygon_point(vertex_radius, sides, k, z1)
        triangles += [(a, b, c), (a, c, d)]
    return triangles


def annulus(inner_vertex_radius, outer_vertex_radius, sides, z):
    """A flat ring between two concentric regular polygons of `sides` sides at height z."""
    triangles = []
    for k in range(sides):
        a, b = polygon_point(inner_vertex_radius, sides, k, z), polygon_point(inner_vertex_radius, sides, k + 1, z)
        c, d = polygon_point(outer_vertex_radius, sides, k + 1, z), polygon_point(outer_vertex_radius, sides, k, z)
        triangles += [(a, b, c), (a, c, d)]
    return triangles


def side_normals_and_widths(apothem, sides, first_side, last_side):
    """For the sides first_side .. last_side - 1 of a regular polygon whose sides
    lie at `apothem`: each side's outward normal angle (rad) and width (m)."""
    width = 2.0 * apothem * math.tan(math.pi / sides)
    return [(2.0 * math.pi * (k + 0.5) / sides, width) for k in range(first_side, last_side)]
