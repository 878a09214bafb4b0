//! `compare` against an independent renderer written here from The Ray Tracer Challenge
//! (chapters 5–11: spheres and planes, the camera, Phong, shadows, reflection, refraction,
//! Schlick), in f64 with glam, not from raysteps' code. Each catalogue mistake is a switch
//! of this renderer, written as a student would make it; `compare` must name that mistake
//! and no other. Also: PPM written by raysteps read back by a reader written here, P3 with
//! comments and P6 read the same, and the bad images `compare` refuses.

use glam::{DMat4, DVec3, DVec4};
use raysteps::class::compare::{self, Comparison, Request};
use raysteps::document::Format;
use raysteps::figure::raster::{Raster, RasterError};
use raysteps::problem::{Input, Lang};

/// A student's ray tracer: the book's, with some of its classic mistakes.
#[derive(Clone, Copy, Default)]
struct Student {
    normal_m_n: bool,
    no_over_point: bool,
    no_ambient: bool,
    light_not_normalised: bool,
    flipped_rows: bool,
    pixel_corner: bool,
    fov_shorter_side: bool,
    book_left: bool,
    no_bounce: bool,
    no_schlick: bool,
}

#[derive(Clone, Copy)]
struct Material {
    colour: DVec3,
    ambient: f64,
    diffuse: f64,
    specular: f64,
    shininess: f64,
    reflective: f64,
    transparency: f64,
    index: f64,
}

#[derive(Clone, Copy)]
enum Kind {
    Sphere,
    Plane,
}

#[derive(Clone, Copy)]
struct Object {
    kind: Kind,
    /// scale, rotate (degrees), translate.
    scale: DVec3,
    rotate: DVec3,
    translate: DVec3,
    material: Material,
}

impl Object {
    fn object_to_world(&self) -> DMat4 {
        let r = |v: f64| v.to_radians();
        DMat4::from_translation(self.translate)
            * DMat4::from_rotation_z(r(self.rotate.z))
            * DMat4::from_rotation_y(r(self.rotate.y))
            * DMat4::from_rotation_x(r(self.rotate.x))
            * DMat4::from_scale(self.scale)
    }

    fn toml(&self, name: &str) -> String {
        let v = |v: DVec3| format!("[{}, {}, {}]", v.x, v.y, v.z);
        let m = &self.material;
        format!(
            "[[objects]]\nname = \"{name}\"\nshape = \"{}\"\nscale = {}\nrotate = {}\ntranslate = {}\n\
             material = {{ colour = {}, ambient = {}, diffuse = {}, specular = {}, shininess = {}, reflective = {}, transparency = {}, refractive_index = {} }}\n",
            match self.kind {
                Kind::Sphere => "sphere",
                Kind::Plane => "plane",
            },
            v(self.scale),
            v(self.rotate),
            v(self.translate),
            v(m.colour),
            m.ambient,
            m.diffuse,
            m.specular,
            m.shininess,
            m.reflective,
            m.transparency,
            m.index
        )
    }
}

struct World {
    /// No light: each hit drawn in one colour on black (chapter 5's silhouette).
    silhouette: bool,
    objects: Vec<Object>,
    light: DVec3,
    depth: u32,
    from: DVec3,
    to: DVec3,
    up: DVec3,
    fov: f64,
    size: [u32; 2],
}

const EPSILON: f64 = 1e-4;

/// One intersection: t and the object.
#[derive(Clone, Copy)]
struct X {
    t: f64,
    k: usize,
}

impl World {
    fn toml(&self) -> String {
        let v = |v: DVec3| format!("[{}, {}, {}]", v.x, v.y, v.z);
        let mut s = String::new();
        for (k, o) in self.objects.iter().enumerate() {
            s += &o.toml(&format!("o{k}"));
        }
        if !self.silhouette {
            s += &format!(
                "[[lights]]\nposition = {}\n[trace]\ndepth = {}\n",
                v(self.light),
                self.depth
            );
        }
        s += &format!(
            "[camera]\nfrom = {}\nto = {}\nup = {}\nfov = {}\nsize = [{}, {}]\npixel = [0, 0]\n",
            v(self.from),
            v(self.to),
            v(self.up),
            self.fov,
            self.size[0],
            self.size[1]
        );
        s
    }

    fn intersect(&self, o: DVec3, d: DVec3) -> Vec<X> {
        let mut xs = Vec::new();
        for (k, object) in self.objects.iter().enumerate() {
            let inv = object.object_to_world().inverse();
            let (oo, od) = (inv.transform_point3(o), inv.transform_vector3(d));
            match object.kind {
                Kind::Sphere => {
                    let a = od.dot(od);
                    let b = 2.0 * od.dot(oo);
                    let c = oo.dot(oo) - 1.0;
                    let disc = b * b - 4.0 * a * c;
                    if disc >= 0.0 {
                        xs.push(X {
                            t: (-b - disc.sqrt()) / (2.0 * a),
                            k,
                        });
                        xs.push(X {
                            t: (-b + disc.sqrt()) / (2.0 * a),
                            k,
                        });
                    }
                }
                Kind::Plane => {
                    if od.y.abs() >= 1e-12 {
                        xs.push(X { t: -oo.y / od.y, k });
                    }
                }
            }
        }
        xs.sort_by(|a, b| a.t.total_cmp(&b.t));
        xs
    }

    fn normal_at(&self, k: usize, p: DVec3, s: Student) -> DVec3 {
        let m = self.objects[k].object_to_world();
        let po = m.inverse().transform_point3(p);
        let n = match self.objects[k].kind {
            Kind::Sphere => po,
            Kind::Plane => DVec3::Y,
        };
        if s.normal_m_n {
            m.transform_vector3(n).normalize()
        } else {
            let w = m.inverse().transpose() * DVec4::new(n.x, n.y, n.z, 0.0);
            w.truncate().normalize()
        }
    }

    fn shadowed(&self, p: DVec3) -> bool {
        let v = self.light - p;
        let distance = v.length();
        self.intersect(p, v.normalize())
            .iter()
            .any(|x| x.t > 0.0 && x.t < distance)
    }

    fn lighting(
        &self,
        m: &Material,
        p: DVec3,
        eyev: DVec3,
        n: DVec3,
        shadow: bool,
        s: Student,
    ) -> DVec3 {
        let effective = m.colour;
        let lightv = if s.light_not_normalised {
            self.light - p
        } else {
            (self.light - p).normalize()
        };
        let ambient = if s.no_ambient {
            DVec3::ZERO
        } else {
            effective * m.ambient
        };
        if shadow {
            return ambient;
        }
        let ldn = lightv.dot(n);
        if ldn < 0.0 {
            return ambient;
        }
        let diffuse = effective * m.diffuse * ldn;
        let reflectv = -lightv - n * 2.0 * (-lightv).dot(n);
        let rde = reflectv.dot(eyev);
        let specular = if rde <= 0.0 {
            DVec3::ZERO
        } else {
            DVec3::ONE * m.specular * rde.powf(m.shininess)
        };
        ambient + diffuse + specular
    }

    fn colour_at(&self, o: DVec3, d: DVec3, remaining: u32, s: Student) -> DVec3 {
        let xs = self.intersect(o, d);
        if self.silhouette {
            return if xs.iter().any(|x| x.t > 0.0) {
                DVec3::new(1.0, 0.0, 0.0)
            } else {
                DVec3::ZERO
            };
        }
        let Some(hit) = xs.iter().position(|x| x.t > 0.0) else {
            return DVec3::ZERO;
        };
        let X { t, k } = xs[hit];
        // prepare_computations, with the containers rule for n1 and n2.
        let (mut n1, mut n2) = (1.0, 1.0);
        let mut containers: Vec<usize> = Vec::new();
        for (i, x) in xs.iter().enumerate() {
            if i == hit {
                n1 = containers
                    .last()
                    .map_or(1.0, |&c| self.objects[c].material.index);
            }
            if let Some(at) = containers.iter().position(|&c| c == x.k) {
                containers.remove(at);
            } else {
                containers.push(x.k);
            }
            if i == hit {
                n2 = containers
                    .last()
                    .map_or(1.0, |&c| self.objects[c].material.index);
                break;
            }
        }
        let point = o + d * t;
        let eyev = -d;
        let mut normalv = self.normal_at(k, point, s);
        if normalv.dot(eyev) < 0.0 {
            normalv = -normalv;
        }
        let over = point + normalv * EPSILON;
        let under = point - normalv * EPSILON;
        let m = self.objects[k].material;
        let shadow_from = if s.no_over_point { point } else { over };
        let surface = self.lighting(&m, point, eyev, normalv, self.shadowed(shadow_from), s);
        let reflected = if m.reflective == 0.0 || remaining < 1 {
            DVec3::ZERO
        } else {
            let r = d - normalv * 2.0 * d.dot(normalv);
            self.colour_at(over, r, remaining - 1, s) * m.reflective
        };
        let refracted = if m.transparency == 0.0 || remaining < 1 {
            DVec3::ZERO
        } else {
            let ratio = n1 / n2;
            let cos_i = eyev.dot(normalv);
            let sin2_t = ratio * ratio * (1.0 - cos_i * cos_i);
            if sin2_t > 1.0 {
                DVec3::ZERO
            } else {
                let cos_t = (1.0 - sin2_t).sqrt();
                let direction = normalv * (ratio * cos_i - cos_t) - eyev * ratio;
                self.colour_at(under, direction, remaining - 1, s) * m.transparency
            }
        };
        if m.reflective > 0.0 && m.transparency > 0.0 && !s.no_schlick {
            let mut cos = eyev.dot(normalv);
            let mut total = false;
            if n1 > n2 {
                let n = n1 / n2;
                let sin2_t = n * n * (1.0 - cos * cos);
                if sin2_t > 1.0 {
                    total = true;
                }
                cos = (1.0 - sin2_t).max(0.0).sqrt();
            }
            let reflectance = if total {
                1.0
            } else {
                let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
                r0 + (1.0 - r0) * (1.0 - cos).powi(5)
            };
            surface + reflected * reflectance + refracted * (1.0 - reflectance)
        } else {
            surface + reflected + refracted
        }
    }

    /// The image the student's program writes.
    fn render(&self, s: Student) -> Raster {
        let forward = (self.to - self.from).normalize();
        let mut left = forward.cross(self.up.normalize());
        if !s.book_left {
            left = left.normalize();
        }
        let true_up = left.cross(forward);
        let orientation = DMat4::from_cols(
            DVec4::new(left.x, true_up.x, -forward.x, 0.0),
            DVec4::new(left.y, true_up.y, -forward.y, 0.0),
            DVec4::new(left.z, true_up.z, -forward.z, 0.0),
            DVec4::W,
        );
        let inverse = (orientation * DMat4::from_translation(-self.from)).inverse();
        let [w, h] = self.size;
        let half_view = (self.fov.to_radians() / 2.0).tan();
        let aspect = f64::from(w) / f64::from(h);
        let longer = (aspect >= 1.0) != s.fov_shorter_side;
        let (half_width, half_height) = if aspect >= 1.0 {
            if longer {
                (half_view, half_view / aspect)
            } else {
                (half_view * aspect, half_view)
            }
        } else if longer {
            (half_view * aspect, half_view)
        } else {
            (half_view, half_view / aspect)
        };
        let pixel_size = half_width * 2.0 / f64::from(w);
        let within = if s.pixel_corner { 0.0 } else { 0.5 };
        let origin = inverse.transform_point3(DVec3::ZERO);
        let mut image = Raster::new(w, h);
        for py in 0..h {
            for px in 0..w {
                let x = half_width - (f64::from(px) + within) * pixel_size;
                let y = half_height - (f64::from(py) + within) * pixel_size;
                let p = inverse.transform_point3(DVec3::new(x, y, -1.0));
                let depth = if s.no_bounce { 0 } else { self.depth };
                let c = self.colour_at(origin, (p - origin).normalize(), depth, s);
                let row = if s.flipped_rows { h - 1 - py } else { py };
                let to8 = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
                image.set(px, row, [to8(c.x), to8(c.y), to8(c.z)]);
            }
        }
        image
    }
}

fn material(colour: [f64; 3]) -> Material {
    Material {
        colour: DVec3::from(colour),
        ambient: 0.1,
        diffuse: 0.7,
        specular: 0.3,
        shininess: 50.0,
        reflective: 0.0,
        transparency: 0.0,
        index: 1.0,
    }
}

/// Two ellipsoids on a floor, seen by a tilted camera (up not perpendicular to the line of
/// sight) in a wide image: every camera mistake and every lighting one shows.
fn matte() -> World {
    World {
        silhouette: false,
        objects: vec![
            Object {
                kind: Kind::Sphere,
                scale: DVec3::new(1.0, 1.5, 0.8),
                rotate: DVec3::new(0.0, 0.0, 30.0),
                translate: DVec3::new(-0.5, 1.5, 0.0),
                material: material([1.0, 0.3, 0.2]),
            },
            Object {
                kind: Kind::Sphere,
                scale: DVec3::new(0.7, 0.4, 0.7),
                rotate: DVec3::ZERO,
                translate: DVec3::new(1.6, 0.4, -0.8),
                material: material([0.2, 0.6, 1.0]),
            },
            Object {
                kind: Kind::Plane,
                scale: DVec3::ONE,
                rotate: DVec3::ZERO,
                translate: DVec3::ZERO,
                material: Material {
                    specular: 0.0,
                    ..material([0.9, 0.9, 0.8])
                },
            },
        ],
        light: DVec3::new(-6.0, 8.0, -6.0),
        depth: 0,
        from: DVec3::new(0.0, 2.5, -6.0),
        to: DVec3::new(0.0, 1.0, 0.0),
        up: DVec3::new(0.0, 1.0, 0.5),
        fov: 60.0,
        size: [48, 36],
    }
}

/// A glass ellipsoid over a mirror floor, two bounces: reflection, refraction and Schlick.
fn glass() -> World {
    let mut w = matte();
    w.objects[0].material = Material {
        colour: DVec3::splat(0.1),
        ambient: 0.1,
        diffuse: 0.1,
        specular: 0.9,
        shininess: 200.0,
        reflective: 0.6,
        transparency: 0.9,
        index: 1.5,
    };
    w.objects[2].material.reflective = 0.4;
    w.depth = 2;
    w.up = DVec3::Y;
    w
}

fn compared(world: &World, student: Raster) -> Comparison {
    let input = Input::from_toml(&world.toml(), "scene.toml").unwrap();
    compare::compare(Request {
        input: &input,
        file: "scene.toml",
        student,
        image_file: "student.ppm",
        pixels: &[],
        format: Format::Json,
        lang: Lang::En,
        templates: None,
    })
    .unwrap()
}

fn named(c: &Comparison) -> Option<&'static str> {
    let named: Vec<_> = c.mistakes.iter().filter(|m| m.named).collect();
    assert!(named.len() <= 1);
    assert_eq!(named.first().map(|m| m.name), c.named);
    c.named
}

#[test]
fn the_books_image_is_the_correction_and_names_no_mistake() {
    for world in [matte(), glass()] {
        let c = compared(&world, world.render(Student::default()));
        // f64 against f32 and the book's fixed offset against raysteps' scaled one: a few
        // silhouette and shadow-edge pixels may part, no more.
        assert!(
            c.differing * 200 <= c.pixels,
            "{} of {} pixels differ",
            c.differing,
            c.pixels
        );
        assert_eq!(named(&c), None);
    }
}

#[test]
fn each_mistake_of_the_catalogue_is_named_and_no_other() {
    type Switch = fn(&mut Student);
    type Case = (&'static str, Switch, fn() -> World);
    let cases: [Case; 10] = [
        ("normal_m_n", |s| s.normal_m_n = true, matte),
        ("shadow_acne", |s| s.no_over_point = true, matte),
        ("no_ambient", |s| s.no_ambient = true, matte),
        (
            "light_not_normalised",
            |s| s.light_not_normalised = true,
            matte,
        ),
        ("flipped_rows", |s| s.flipped_rows = true, matte),
        ("pixel_corner", |s| s.pixel_corner = true, matte),
        ("fov_shorter_side", |s| s.fov_shorter_side = true, matte),
        ("book_left", |s| s.book_left = true, matte),
        ("no_bounce", |s| s.no_bounce = true, glass),
        ("no_schlick", |s| s.no_schlick = true, glass),
    ];
    let mut failures = Vec::new();
    for (name, switch, world) in cases {
        let world = world();
        let mut student = Student::default();
        switch(&mut student);
        let c = compared(&world, world.render(student));
        assert!(c.differing > 0, "{name}: the mistake shows");
        if named(&c) != Some(name) {
            failures.push(format!(
                "{name}: named {:?}; explained {:?}, correct {}",
                c.named,
                c.mistakes
                    .iter()
                    .map(|m| (m.name, m.explained))
                    .collect::<Vec<_>>(),
                c.correct
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn two_changed_pixels_name_no_mistake() {
    let world = matte();
    let input = Input::from_toml(&world.toml(), "scene.toml").unwrap();
    let options = raysteps::document::Options::new(Format::Json);
    let reference = raysteps::document::CameraImage::of(&input, &options)
        .unwrap()
        .image();
    // The identical image: nothing differs.
    let same = compared(&world, reference.clone());
    assert_eq!((same.differing, same.named), (0, None));
    // One pixel off by 3 steps on one channel: exactly one differs.
    let mut one = reference.clone();
    let p = one.pixel(10, 20);
    let moved = if p[0] <= 252 { p[0] + 3 } else { p[0] - 3 };
    one.set(10, 20, [moved, p[1], p[2]]);
    let c = compared(&world, one);
    assert_eq!(c.differing, 1);
    // Two pixels far off: they differ, and no mistake explains them.
    let mut two = reference.clone();
    for (x, y) in [(5, 30), (40, 7)] {
        let q = two.pixel(x, y);
        two.set(x, y, q.map(|v| v ^ 0x80));
    }
    let c = compared(&world, two);
    assert_eq!(c.differing, 2);
    assert_eq!(named(&c), None);
    assert_eq!(c.worked.len(), 1);
    assert!([[5, 30], [40, 7]].contains(&c.worked[0].pixel));
}

/// A PPM P3 reader written here: tokens after stripping comments.
fn read_p3(bytes: &[u8]) -> (u32, u32, u32, Vec<u8>) {
    let text = String::from_utf8(bytes.to_vec()).unwrap();
    let tokens: Vec<&str> = text
        .lines()
        .map(|l| l.split('#').next().unwrap())
        .flat_map(str::split_whitespace)
        .collect();
    assert_eq!(tokens[0], "P3");
    let n = |k: usize| tokens[k].parse::<u32>().unwrap();
    let values = tokens[4..]
        .iter()
        .map(|t| t.parse::<u8>().unwrap())
        .collect();
    (n(1), n(2), n(3), values)
}

#[test]
fn the_ppm_is_the_books_and_reads_back() {
    let world = matte();
    let input = Input::from_toml(&world.toml(), "scene.toml").unwrap();
    let options = raysteps::document::Options::new(Format::Json);
    let image = raysteps::document::CameraImage::of(&input, &options)
        .unwrap()
        .image();
    let ppm = image.to_ppm();
    // canvas_to_ppm: lines of at most 70 characters, a final newline.
    assert!(ppm.ends_with(b"\n"));
    let text = String::from_utf8(ppm.clone()).unwrap();
    assert!(text.lines().all(|l| l.len() <= 70));
    assert!(text.starts_with("P3\n48 36\n255\n"));
    let (w, h, max, values) = read_p3(&ppm);
    assert_eq!((w, h, max), (48, 36, 255));
    assert_eq!(values, image.rgb);
    assert_eq!(Raster::read(&ppm).unwrap(), image);
    // The book's own: a 5 × 3 canvas, (1.5, 0, 0) at (0, 0), (0, 0.5, 0) at (2, 1),
    // (−0.5, 0, 1) at (4, 2).
    let mut canvas = Raster::new(5, 3);
    canvas.set(0, 0, [255, 0, 0]);
    canvas.set(2, 1, [0, 128, 0]);
    canvas.set(4, 2, [0, 0, 255]);
    assert_eq!(
        String::from_utf8(canvas.to_ppm()).unwrap(),
        "P3\n5 3\n255\n255 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 128 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0 0 0 0 0 0 255\n"
    );
    // Splitting long lines: a 10 × 2 canvas of (1, 0.8, 0.6).
    let mut long = Raster::new(10, 2);
    for y in 0..2 {
        for x in 0..10 {
            long.set(x, y, [255, 204, 153]);
        }
    }
    let row1 = "255 204 153 255 204 153 255 204 153 255 204 153 255 204 153 255 204";
    let row2 = "153 255 204 153 255 204 153 255 204 153 255 204 153";
    assert_eq!(
        String::from_utf8(long.to_ppm()).unwrap(),
        format!("P3\n10 2\n255\n{row1}\n{row2}\n{row1}\n{row2}\n")
    );
}

#[test]
fn p3_with_comments_p6_and_png_read_the_same() {
    let p3 = b"P3\n# a student's comment\n2 2 # width height\n15\n15 0 0  0 15 0\n0 0 15\n# more\n15 15 15\n";
    let p6: Vec<u8> = [
        b"P6 2 2\n15\n".to_vec(),
        vec![15, 0, 0, 0, 15, 0, 0, 0, 15, 15, 15, 15],
    ]
    .concat();
    let expected = Raster {
        width: 2,
        height: 2,
        rgb: vec![255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255],
    };
    assert_eq!(Raster::read(p3).unwrap(), expected);
    assert_eq!(Raster::read(&p6).unwrap(), expected);
    assert_eq!(Raster::read(&expected.to_png()).unwrap(), expected);
    // Sixteen bits a channel in P6: big-endian.
    let p6_16: Vec<u8> = [
        b"P6 1 1 65535\n".to_vec(),
        vec![0xff, 0xff, 0x80, 0x00, 0, 0],
    ]
    .concat();
    assert_eq!(Raster::read(&p6_16).unwrap().rgb, [255, 128, 0]);
}

#[test]
fn bad_images_are_refused_with_their_place() {
    // Truncated: 4 values of 12.
    assert_eq!(
        Raster::read(b"P3\n2 2\n255\n1 2 3 4\n"),
        Err(RasterError::Truncated {
            read: 4,
            expected: 12
        })
    );
    // A huge header is refused before any pixel is stored.
    assert_eq!(
        Raster::read(b"P3\n20000 20000\n255\n0 0 0\n"),
        Err(RasterError::TooLarge {
            width: "20000".into(),
            height: "20000".into()
        })
    );
    assert!(matches!(
        Raster::read(b"P6 20000 20000 255\n"),
        Err(RasterError::TooLarge { .. })
    ));
    assert_eq!(Raster::read(b"hello"), Err(RasterError::NotAnImage));
    // A value above the maximum, at line 4, column 3.
    match Raster::read(b"P3\n1 1\n255\n0 256 0\n") {
        Err(RasterError::Malformed { line, column, what }) => {
            assert_eq!((line, column), (4, 3), "{what}");
            assert!(what.contains("256"), "{what}");
        }
        other => panic!("{other:?}"),
    }
    match Raster::read(b"P3\n1 x\n255\n") {
        Err(RasterError::Malformed { line, column, .. }) => assert_eq!((line, column), (2, 3)),
        other => panic!("{other:?}"),
    }
}

/// A PPM holds exactly what its header says (#44 item 14): a value or text after the last
/// pixel is refused where it is, a number past u64 is quoted as written, and a P6 sample
/// is named by its byte, pixel and channel, not by a header position.
#[test]
fn a_ppm_holds_exactly_its_pixels_and_errors_name_the_sample() {
    let malformed = |bytes: &[u8]| match Raster::read(bytes) {
        Err(RasterError::Malformed { line, column, what }) => (line, column, what),
        other => panic!("{other:?}"),
    };
    // A row more than the header says, at line 5.
    let (line, column, what) = malformed(b"P3\n1 1\n255\n0 0 0\n1 2 3\n");
    assert_eq!((line, column), (5, 1));
    assert!(what.contains("more values than the 1 × 1 pixels"), "{what}");
    let (line, column, what) = malformed(b"P3\n1 1\n255\n0 0 0 junk\n");
    assert_eq!((line, column), (4, 7));
    assert!(what.contains("text after the last pixel"), "{what}");
    // Trailing blanks and comments are not values.
    assert!(Raster::read(b"P3\n1 1\n255\n0 0 0\n\n# end\n  \n").is_ok());
    // The value's pixel and channel: sample 4 is the green of pixel (1, 0).
    let (line, column, what) = malformed(b"P3\n2 1\n255\n0 0 0 0 300 0\n");
    assert_eq!((line, column), (4, 9));
    assert!(what.contains("the green of pixel (1, 0) is 300"), "{what}");
    // Numbers as written, past u64 too.
    let huge = "99999999999999999999999";
    match Raster::read(format!("P3\n{huge} 1\n255\n").as_bytes()) {
        Err(e @ RasterError::TooLarge { .. }) => assert!(e.to_string().contains(huge), "{e}"),
        other => panic!("{other:?}"),
    }
    let (_, _, what) = malformed(format!("P3\n1 1\n{huge}\n0 0 0\n").as_bytes());
    assert!(what.contains(huge), "{what}");
    // P6: the sample's byte (11 header bytes, then sample 4 at byte 15), pixel and channel.
    assert_eq!(
        Raster::read(b"P6 2 1 200\n\x00\x00\x00\x00\xff\x00"),
        Err(RasterError::Sample {
            offset: 15,
            pixel: [1, 0],
            channel: 1,
            what: "a value of 255, above the maximum 200".into()
        })
    );
    // P6: bytes after the last pixel, but a line's end is allowed.
    match Raster::read(b"P6 1 1 255\n\x00\x00\x00garbage") {
        Err(RasterError::After { offset, what }) => {
            assert_eq!(offset, 14);
            assert!(what.contains("7 bytes follow the last pixel"), "{what}");
        }
        other => panic!("{other:?}"),
    }
    assert!(Raster::read(b"P6 1 1 255\n\x00\x00\x00\n").is_ok());
}

/// `compare` reads the P3 that raysteps writes for the largest camera it allows (#44 item
/// 10): 4096 × 4096 white pixels, the longest values, fit the image cap. Each row starts a
/// line, so the file is the header and 4096 times one row's lines.
#[test]
fn the_largest_camera_images_p3_fits_the_image_cap() {
    let side = raysteps::problem::MAX_IMAGE_SIDE;
    let mut row = Raster::new(side, 1);
    row.rgb.fill(255);
    let header = format!("P3\n{side} 1\n255\n").len();
    let row_bytes = row.to_ppm().len() - header;
    let file = format!("P3\n{side} {side}\n255\n").len() + row_bytes * side as usize;
    assert!(file as u64 <= raysteps::input::MAX_IMAGE_BYTES, "{file}");
    // And the reader takes such rows: 64 of them, read back as written.
    let mut tall = Raster::new(side, 64);
    tall.rgb.fill(255);
    assert_eq!(Raster::read(&tall.to_ppm()).unwrap(), tall);
}

fn run(args: &[&str]) -> std::process::Output {
    crate::common::raysteps_command()
        .args(args)
        .output()
        .unwrap()
}

/// `run` with its messages in English (`common::english`).
fn run_en(args: &[&str]) -> std::process::Output {
    run(&crate::common::english(args))
}

#[test]
fn compare_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name).to_string_lossy().into_owned();
    let world = matte();
    std::fs::write(path("scene.toml"), world.toml()).unwrap();
    // raysteps' own image, as PPM: the same, exit 0.
    let o = run_en(&[
        "render",
        "--camera",
        &path("scene.toml"),
        "-o",
        &path("mine.ppm"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = run_en(&[
        "compare",
        &path("scene.toml"),
        &path("mine.ppm"),
        "--lang",
        "en",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("within one 8-bit step"));
    // A student's image upside down, as PNG: exit 1, named, with its pictures and JSON.
    let flipped = Student {
        flipped_rows: true,
        ..Student::default()
    };
    std::fs::write(path("student.png"), world.render(flipped).to_png()).unwrap();
    let o = run_en(&[
        "compare",
        &path("scene.toml"),
        &path("student.png"),
        "--format",
        "json",
        "--pixel",
        "3,4",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["pixels"], 48 * 36);
    let named: Vec<&str> = v["mistakes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["named"] == true)
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(named, ["flipped_rows"]);
    assert_eq!(v["worked"][0]["pixel"], serde_json::json!([3, 4]));
    for key in ["differing", "classes", "max_difference", "mean_difference"] {
        assert!(!v[key].is_null(), "{key}");
    }
    let o = run_en(&[
        "compare",
        &path("scene.toml"),
        &path("student.png"),
        "-o",
        &path("out"),
        "--format",
        "html",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let html = std::fs::read_to_string(dir.path().join("out/scene-student-compare.html")).unwrap();
    assert!(html.contains("data:image/png;base64,") && html.contains("<details"));
    // One page: the worked pixel's correction is a part of it, not a page of its own.
    assert_eq!(html.matches("<!DOCTYPE").count(), 1);
    assert_eq!(html.matches("<title>").count(), 1);
    let o = run_en(&[
        "compare",
        &path("scene.toml"),
        &path("student.png"),
        "-o",
        &path("md"),
    ]);
    assert_eq!(o.status.code(), Some(1));
    for f in [
        "scene-student-compare.md",
        "scene-student-compare-diff.png",
        "scene-student-compare-side-by-side.png",
    ] {
        assert!(dir.path().join("md").join(f).is_file(), "{f}");
    }
    // A second student's report in the same folder keeps the first one's files.
    std::fs::copy(path("student.png"), path("other.png")).unwrap();
    let o = run_en(&[
        "compare",
        &path("scene.toml"),
        &path("other.png"),
        "-o",
        &path("md"),
    ]);
    assert_eq!(o.status.code(), Some(1));
    for f in [
        "scene-student-compare.md",
        "scene-student-compare-diff.png",
        "scene-other-compare.md",
        "scene-other-compare-side-by-side.png",
    ] {
        assert!(dir.path().join("md").join(f).is_file(), "{f}");
    }
    // Bad images: one sentence naming the file, exit 2.
    let bad = [
        (
            "truncated.ppm",
            b"P3\n48 36\n255\n0 0 0\n".to_vec(),
            "ends after 3",
        ),
        ("small.ppm", Raster::new(10, 10).to_ppm(), "10 × 10"),
        (
            "text.ppm",
            b"not an image".to_vec(),
            "PPM (P3 or P6) or a PNG",
        ),
        (
            "huge.ppm",
            b"P6 20000 20000 255\n".to_vec(),
            "20000 × 20000",
        ),
    ];
    for (name, bytes, says) in bad {
        std::fs::write(path(name), bytes).unwrap();
        let o = run_en(&["compare", &path("scene.toml"), &path(name)]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(name) && err.contains(says), "{name}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}

#[test]
fn without_a_light_the_silhouettes_are_compared_and_the_camera_mistakes_named() {
    // Chapter 5's first picture: each hit in red on black. The book's is the correction's
    // silhouette; upside down, or with the field of view across the shorter side, it is
    // named so.
    let world = World {
        silhouette: true,
        ..matte()
    };
    let c = compared(&world, world.render(Student::default()));
    assert!(c.silhouettes);
    assert!(c.differing * 200 <= c.pixels, "{} differ", c.differing);
    assert_eq!(named(&c), None);
    let flipped = Student {
        flipped_rows: true,
        ..Student::default()
    };
    let shorter = Student {
        fov_shorter_side: true,
        ..Student::default()
    };
    for (name, student) in [("flipped_rows", flipped), ("fov_shorter_side", shorter)] {
        let c = compared(&world, world.render(student));
        assert!(c.differing > 0, "{name}");
        assert_eq!(named(&c), Some(name), "{:?}", c.mistakes);
    }
}

/// Whether the page driver is here (see `common::page_driver`).
fn driver() -> bool {
    crate::common::page_driver()
}

#[test]
fn the_image_page_compares_offline_as_compare_does() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name);
    let world = matte();
    std::fs::write(path("scene.toml"), world.toml()).unwrap();
    let o = run(&[
        "exercise",
        path("scene.toml").to_str().unwrap(),
        "--image",
        "--lang",
        "en",
        "-o",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let images = [
        (
            "flipped.png",
            Student {
                flipped_rows: true,
                ..Student::default()
            },
            true,
        ),
        (
            "left.ppm",
            Student {
                book_left: true,
                ..Student::default()
            },
            false,
        ),
        ("correct.ppm", Student::default(), false),
    ];
    let mut files = Vec::new();
    let mut expected = Vec::new();
    for (name, student, png) in images {
        let image = world.render(student);
        std::fs::write(
            path(name),
            if png { image.to_png() } else { image.to_ppm() },
        )
        .unwrap();
        let c = compared(&world, image);
        expected.push((c.differing, c.named.unwrap_or("")));
        files.push(path(name).display().to_string());
    }
    // A P6 of the wrong size, and a text file.
    let small = Raster::new(8, 8);
    let p6 = [b"P6 8 8 255\n".to_vec(), small.rgb.clone()].concat();
    std::fs::write(path("small.ppm"), p6).unwrap();
    std::fs::write(path("notes.txt"), "hello").unwrap();
    files.push(path("small.ppm").display().to_string());
    files.push(path("notes.txt").display().to_string());
    let request = serde_json::json!({
        "page": path("scene.html").display().to_string(),
        "images": files,
        "screenshot": path("shot.png").display().to_string(),
    });
    let v = crate::common::page_script("image.mjs", &request);
    assert_eq!(v["errors"], serde_json::json!([]), "{v}");
    // No request but the page itself.
    for r in v["requests"].as_array().unwrap() {
        assert!(r.as_str().unwrap().starts_with("file://"), "{r}");
    }
    let results = v["results"].as_array().unwrap();
    for (k, (differing, named)) in expected.iter().enumerate() {
        assert_eq!(results[k]["differing"], *differing, "{}", results[k]);
        assert_eq!(results[k]["named"], *named, "{}", results[k]);
    }
    assert_eq!(expected[0].1, "flipped_rows");
    assert_eq!(expected[1].1, "book_left");
    assert!(
        results[3]["error"].as_str().unwrap().contains("8 × 8"),
        "{}",
        results[3]
    );
    assert!(
        results[4]["error"].as_str().unwrap().contains("PPM"),
        "{}",
        results[4]
    );
}

#[test]
fn the_image_page_compares_silhouettes_without_a_light() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name);
    let world = World {
        silhouette: true,
        ..matte()
    };
    std::fs::write(path("scene.toml"), world.toml()).unwrap();
    let o = run(&[
        "exercise",
        path("scene.toml").to_str().unwrap(),
        "--image",
        "--lang",
        "en",
        "-o",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let flipped = world.render(Student {
        flipped_rows: true,
        ..Student::default()
    });
    std::fs::write(path("flipped.png"), flipped.to_png()).unwrap();
    let expected = compared(&world, flipped);
    let request = serde_json::json!({
        "page": path("scene.html").display().to_string(),
        "images": [path("flipped.png").display().to_string()],
    });
    let v = crate::common::page_script("image.mjs", &request);
    assert_eq!(v["errors"], serde_json::json!([]), "{v}");
    let result = &v["results"][0];
    assert_eq!(result["differing"], expected.differing, "{result}");
    assert_eq!(result["named"], "flipped_rows", "{result}");
    assert!(
        result["text"]
            .as_str()
            .unwrap()
            .contains(&crate::common::lit::say("compare_silhouettes")),
        "{result}"
    );
}
