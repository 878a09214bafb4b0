"""An independent small ray tracer, written for the tests from The Ray Tracer Challenge's
formulas (chapters 1-9, 11-14 and 15's triangles), not from raysteps' code. It is the
adapter module a student would write over their own tracer (see the header of a file
`raysteps vectors --format pytest` writes), so that the generated tests run against it.

RAYSTEPS_PLANT names one catalogue mistake to make on purpose (its id, as
`raysteps mistakes` lists them); the tests then check that exactly the vectors naming that
mistake fail.
"""

import math
import os

PLANT = os.environ.get("RAYSTEPS_PLANT", "")
EPS = 1e-10


def planted(mistake):
    return PLANT == "mistake_" + mistake


# Tuples: (x, y, z, w).
def point(x, y, z):
    return (float(x), float(y), float(z), 1.0)


def vector(x, y, z):
    return (float(x), float(y), float(z), 0.0)


def xyz(t):
    return (t[0], t[1], t[2])


def dot(a, b):
    return sum(a[i] * b[i] for i in range(4))


def cross(a, b):
    return vector(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def sub(a, b):
    return tuple(a[i] - b[i] for i in range(4))


def magnitude(v):
    return math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2 + v[3] ** 2)


def normalize(v):
    m = magnitude(v)
    return tuple(c / m for c in v)


# Matrices: four rows of four numbers.
def matrix(rows):
    return [[float(x) for x in r] for r in rows]


def rows(m):
    return m


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def translation(x, y, z):
    m = identity()
    m[0][3], m[1][3], m[2][3] = x, y, z
    return m


def scaling(x, y, z):
    m = identity()
    m[0][0], m[1][1], m[2][2] = x, y, z
    return m


def shearing(xy, xz, yx, yz, zx, zy):
    return [[1, xy, xz, 0], [yx, 1, yz, 0], [zx, zy, 1, 0], [0, 0, 0, 1.0]]


def _angle(r):
    return -r if planted("rotation_sign") else r


def rotation_x(r):
    r = _angle(r)
    c, s = math.cos(r), math.sin(r)
    return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]]


def rotation_y(r):
    r = _angle(r)
    c, s = math.cos(r), math.sin(r)
    return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]]


def rotation_z(r):
    r = _angle(r)
    c, s = math.cos(r), math.sin(r)
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]


def _product(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def multiply(a, b):
    return _product(b, a) if planted("wrong_order") else _product(a, b)


def times(m, t):
    return tuple(sum(m[i][k] * t[k] for k in range(4)) for i in range(4))


def transpose(m):
    return [[m[j][i] for j in range(4)] for i in range(4)]


def _determinant(m):
    if len(m) == 2:
        return m[0][0] * m[1][1] - m[0][1] * m[1][0]
    return sum(m[0][c] * _cofactor(m, 0, c) for c in range(len(m)))


def _submatrix(m, row, col):
    return [[m[i][j] for j in range(len(m)) if j != col] for i in range(len(m)) if i != row]


def _cofactor(m, row, col):
    minor = _determinant(_submatrix(m, row, col))
    return -minor if (row + col) % 2 else minor


def inverse(m):
    d = _determinant(m)
    return [[_cofactor(m, col, row) / d for col in range(4)] for row in range(4)]


# Rays.
def ray(origin, direction):
    if planted("world_direction_normalised"):
        direction = normalize(direction)
    return (origin, direction)


def origin(r):
    return r[0]


def direction(r):
    return r[1]


def transform(r, m):
    o, d = r
    if planted("translation_forgotten"):
        o2 = times(m, (o[0], o[1], o[2], 0.0))
        o2 = (o2[0], o2[1], o2[2], 1.0)
    else:
        o2 = times(m, o)
    if planted("direction_as_point"):
        d2 = times(m, (d[0], d[1], d[2], 1.0))
        d2 = (d2[0], d2[1], d2[2], 0.0)
    else:
        d2 = times(m, d)
    if planted("direction_normalised"):
        d2 = normalize(d2)
    return (o2, d2)


def position(r, t):
    o, d = r
    return tuple(o[i] + d[i] * t for i in range(4))


# Shapes.
def shape(kind, minimum=None, maximum=None, closed=None, corners=None):
    s = {"kind": kind, "transform": identity()}
    s["minimum"] = -math.inf if minimum is None else minimum
    s["maximum"] = math.inf if maximum is None else maximum
    s["closed"] = bool(closed)
    if corners:
        s["p1"], s["p2"], s["p3"] = corners
        s["e1"], s["e2"] = sub(corners[1], corners[0]), sub(corners[2], corners[0])
        s["normal"] = normalize(cross(s["e2"], s["e1"]))
    return s


def set_transform(s, m):
    s["transform"] = m


def _sphere(o, d):
    a = dot(d, d)
    o3 = (o[0], o[1], o[2], 0.0)
    b = 2 * dot(d, o3)
    if planted("sign_of_b"):
        b = -b
    c = dot(o3, o3) - (0 if planted("c_without_minus_one") else 1)
    disc = b * b - 4 * a * c
    if disc < 0:
        return []
    return [(-b - math.sqrt(disc)) / (2 * a), (-b + math.sqrt(disc)) / (2 * a)]


def _check_axis(o, d):
    lo, hi = -1 - o, 1 - o
    if abs(d) >= EPS:
        tmin, tmax = lo / d, hi / d
    else:
        # Parallel to the slab: every t inside it or none. (The book's lo * inf is NaN for
        # a ray in a face's plane, lo = 0; the slab is closed, so such a ray is inside.)
        return (-math.inf, math.inf) if lo <= 0 <= hi else (math.inf, -math.inf)
    return (tmax, tmin) if tmin > tmax else (tmin, tmax)


def _cube(o, d):
    axes = [_check_axis(o[i], d[i]) for i in range(3)]
    tmin = max(a[0] for a in axes)
    tmax = min(a[1] for a in axes)
    return [] if tmin > tmax else [tmin, tmax]


def _caps(s, o, d, radius):
    if not s["closed"] or planted("cap_forgotten") or abs(d[1]) < EPS:
        return []
    xs = []
    for y in (s["minimum"], s["maximum"]):
        t = (y - o[1]) / d[1]
        x, z = o[0] + t * d[0], o[2] + t * d[2]
        if x * x + z * z <= radius(y) ** 2:
            xs.append(t)
    return xs


def _bounded(s, o, d, ts):
    if planted("root_outside_bounds"):
        return ts
    return [t for t in ts if s["minimum"] < o[1] + t * d[1] < s["maximum"]]


def _revolved(s, o, d, cone):
    k = -1.0 if cone else 0.0
    a = d[0] ** 2 + k * d[1] ** 2 + d[2] ** 2
    b = 2 * (o[0] * d[0] + k * o[1] * d[1] + o[2] * d[2])
    c = o[0] ** 2 + k * o[1] ** 2 + o[2] ** 2 - (0 if cone else 1)
    side = []
    if abs(a) < EPS:
        if cone and abs(b) >= EPS:
            # b·t + c = 0. (The book prints t = −c/(2b), with its b already 2(…): the
            # point it gives is off the cone, e.g. t = 0.35355 for its ray parallel to a
            # half, where (0, 0.25, −0.75) has x² + z² ≠ y²; −c/b gives 0.70711, on it.)
            side = [-c / b]
    else:
        disc = b * b - 4 * a * c
        if disc >= 0:
            side = sorted([(-b - math.sqrt(disc)) / (2 * a), (-b + math.sqrt(disc)) / (2 * a)])
    radius = (lambda y: abs(y)) if cone else (lambda y: 1.0)
    return sorted(_bounded(s, o, d, side) + _caps(s, o, d, radius))


def _triangle(s, o, d):
    dir_cross_e2 = cross(d, s["e2"])
    det = dot(s["e1"], dir_cross_e2)
    if abs(det) < EPS:
        return []
    f = 1.0 / det
    p1_to_origin = sub(o, s["p1"])
    u = f * dot(p1_to_origin, dir_cross_e2)
    if u < 0 or u > 1:
        return []
    origin_cross_e1 = cross(p1_to_origin, s["e1"])
    v = f * dot(d, origin_cross_e1)
    if v < 0 or u + v > 1:
        return []
    return [f * dot(s["e2"], origin_cross_e1)]


def local_intersect(s, r):
    o, d = r
    kind = s["kind"]
    if kind == "sphere":
        return _sphere(o, d)
    if kind == "plane":
        return [] if abs(d[1]) < EPS else [-o[1] / d[1]]
    if kind == "cube":
        return _cube(o, d)
    if kind in ("cylinder", "cone"):
        return _revolved(s, o, d, kind == "cone")
    return _triangle(s, o, d)


def intersect(s, r):
    return local_intersect(s, transform(r, inverse(s["transform"])))


def hit(s, ts):
    ts = sorted(ts)
    if planted("negative_root"):
        return ts[0] if ts else None
    for i, t in enumerate(ts):
        if t > 0:
            if planted("second_root") and i + 1 < len(ts):
                return ts[i + 1]
            return t
    return None


def local_normal_at(s, p):
    kind = s["kind"]
    x, y, z = p[0], p[1], p[2]
    if kind == "sphere":
        n = vector(x, y, z)
    elif kind == "plane":
        n = vector(0, 1, 0)
    elif kind == "cube":
        m = max(abs(x), abs(y), abs(z))
        n = vector(x, 0, 0) if m == abs(x) else vector(0, y, 0) if m == abs(y) else vector(0, 0, z)
    elif kind in ("cylinder", "cone"):
        dist = x * x + z * z
        cap = (lambda y: y * y) if kind == "cone" else (lambda y: 1.0)
        if dist < cap(s["maximum"]) and y >= s["maximum"] - EPS:
            n = vector(0, 1, 0)
        elif dist < cap(s["minimum"]) and y <= s["minimum"] + EPS:
            n = vector(0, -1, 0)
        elif kind == "cylinder":
            n = vector(x, 0, z)
        else:
            ny = math.sqrt(dist)
            n = vector(x, -ny if y > 0 else ny, z)
            n = normalize(n)
    else:
        n = s["normal"]
    if planted("normal_flipped"):
        n = tuple(-c for c in n)
    return n


def normal_at(s, p):
    m = s["transform"]
    inv = inverse(m)
    local = local_normal_at(s, times(inv, p))
    if planted("object_normal_as_world"):
        return local
    if planted("normal_not_inverse_transpose"):
        world = times(m, local)
    elif planted("inverse_not_transposed"):
        world = times(inv, local)
    else:
        world = times(transpose(inv), local)
    world = (world[0], world[1], world[2], 0.0)
    return world if planted("normal_not_normalised") else normalize(world)


# The camera (chapter 7). RAYSTEPS_PLANT may also name an image mistake of
# `raysteps mistakes` (pixel_corner, fov_shorter_side, book_left).
def planted_image(mistake):
    return PLANT == mistake


def view_transform(from_, to, up):
    forward = normalize(sub(to, from_))
    left = cross(forward, normalize(up))
    if not planted_image("book_left"):
        left = normalize(left)
    true_up = cross(left, forward)
    orientation = [
        [left[0], left[1], left[2], 0.0],
        [true_up[0], true_up[1], true_up[2], 0.0],
        [-forward[0], -forward[1], -forward[2], 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
    return multiply(orientation, translation(-from_[0], -from_[1], -from_[2]))


def camera(hsize, vsize, field_of_view, transform=None):
    c = {"hsize": hsize, "vsize": vsize, "fov": field_of_view}
    c["transform"] = identity() if transform is None else transform
    half_view = math.tan(field_of_view / 2)
    aspect = hsize / vsize
    wide = aspect >= 1
    if planted_image("fov_shorter_side"):
        wide = not wide
    if wide:
        c["half_width"], c["half_height"] = half_view, half_view / aspect
    else:
        c["half_width"], c["half_height"] = half_view * aspect, half_view
    c["pixel_size"] = c["half_width"] * 2 / hsize
    return c


def pixel_size(c):
    return c["pixel_size"]


def ray_for_pixel(c, px, py):
    within = 0.0 if planted_image("pixel_corner") else 0.5
    xoffset = (px + within) * c["pixel_size"]
    yoffset = (py + within) * c["pixel_size"]
    world_x = c["half_width"] - xoffset
    world_y = c["half_height"] - yoffset
    inv = inverse(c["transform"])
    pixel = times(inv, point(world_x, world_y, -1))
    origin_ = times(inv, point(0, 0, 0))
    return ray(origin_, normalize(sub(pixel, origin_)))


# Light and shading (chapters 6, 8 and 11).
def material(colour, ambient, diffuse, specular, shininess):
    return {
        "colour": tuple(colour),
        "ambient": ambient,
        "diffuse": diffuse,
        "specular": specular,
        "shininess": shininess,
    }


def point_light(position, intensity):
    return {"position": position, "intensity": tuple(intensity)}


def reflect(v, n):
    k = 2 * dot(v, n)
    return tuple(v[i] - n[i] * k for i in range(4))


def lighting(m, light, position, eyev, normalv, in_shadow):
    effective = [m["colour"][k] * light["intensity"][k] for k in range(3)]
    lightv = sub(light["position"], position)
    if not planted("lightv_not_normalised"):
        lightv = normalize(lightv)
    ambient = [0.0 if planted("ambient_forgotten") else e * m["ambient"] for e in effective]
    if in_shadow:
        return ambient
    light_dot_normal = dot(lightv, normalv)
    if light_dot_normal < 0:
        return ambient
    diffuse = [e * m["diffuse"] * light_dot_normal for e in effective]
    if planted("reflected_lightv"):
        reflectv = reflect(lightv, normalv)
    else:
        reflectv = reflect(tuple(-c for c in lightv), normalv)
    reflect_dot_eye = dot(reflectv, eyev)
    if reflect_dot_eye <= 0:
        specular = [0.0, 0.0, 0.0]
    else:
        factor = reflect_dot_eye ** m["shininess"]
        specular = [light["intensity"][k] * m["specular"] * factor for k in range(3)]
    return [ambient[k] + diffuse[k] + specular[k] for k in range(3)]


def _indices(n1, n2):
    return (n2, n1) if planted("indices_inverted") else (n1, n2)


def refracted_direction(eyev, normalv, n1, n2):
    n1, n2 = _indices(n1, n2)
    n_ratio = n1 / n2
    cos_i = dot(eyev, normalv)
    sin2_t = n_ratio**2 * (1 - cos_i**2)
    if sin2_t > 1:
        return None
    cos_t = math.sqrt(1.0 - sin2_t)
    return tuple(normalv[i] * (n_ratio * cos_i - cos_t) - eyev[i] * n_ratio for i in range(4))


def schlick(eyev, normalv, n1, n2):
    n1, n2 = _indices(n1, n2)
    cos = dot(eyev, normalv)
    if n1 > n2:
        n = n1 / n2
        sin2_t = n**2 * (1.0 - cos**2)
        if sin2_t > 1.0:
            return 1.0
        cos = math.sqrt(1.0 - sin2_t)
    r0 = ((n1 - n2) / (n1 + n2)) ** 2
    return r0 + (1 - r0) * (1 - cos) ** 5
