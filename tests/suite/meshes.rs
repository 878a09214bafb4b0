//! Triangle meshes (#32): The Ray Tracer Challenge's chapter 15 scenarios (the obj parser,
//! smooth triangles), the hierarchy against brute force on random meshes, exactly and in
//! f64, and bad models refused at their place.

use raysteps::exact::Exact;
use raysteps::geometry::linalg::Vec3;
use raysteps::geometry::shape::mesh::{Mesh, MeshData, brute_force};
use raysteps::geometry::shape::{Formulas, Hits, Ray, Shape, Silent};
use raysteps::problem::Input;
use raysteps::problem::obj::read_obj;
use raysteps::rng::SplitMix64;

fn exact(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

fn point(x: &str, y: &str, z: &str) -> Vec3<Exact> {
    Vec3::new(exact(x), exact(y), exact(z))
}

fn obj(text: &str) -> MeshData {
    read_obj(text, "model.obj", "model.obj").unwrap()
}

#[test]
fn ignoring_unrecognized_lines() {
    let data = obj(
        "There was a young lady named Bright\nwho traveled much faster than light.\nShe set out one day\nin a relative way,\nand came back the previous night.\n",
    );
    assert!(data.vertices.is_empty() && data.triangles.is_empty());
    let ignored: usize = data.source.unwrap().ignored.iter().map(|(_, n)| n).sum();
    assert_eq!(ignored, 5);
}

#[test]
fn vertex_records() {
    let data = obj("v -1 1 0\nv -1.0000 0.5000 0.0000\nv 1 0 0\nv 1 1 0\n");
    assert_eq!(
        data.vertices,
        [
            point("-1", "1", "0"),
            point("-1", "1/2", "0"),
            point("1", "0", "0"),
            point("1", "1", "0")
        ]
    );
}

#[test]
fn parsing_triangle_faces_and_triangulating_polygons() {
    let data = obj("v -1 1 0\nv -1 0 0\nv 1 0 0\nv 1 1 0\n\nf 1 2 3\nf 1 3 4\n");
    assert_eq!(data.triangles, [[0, 1, 2], [0, 2, 3]]);
    let data = obj("v -1 1 0\nv -1 0 0\nv 1 0 0\nv 1 1 0\nv 0 2 0\n\nf 1 2 3 4 5\n");
    assert_eq!(data.triangles, [[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
}

#[test]
fn triangles_in_groups() {
    let data = obj(
        "v -1 1 0\nv -1 0 0\nv 1 0 0\nv 1 1 0\ng FirstGroup\nf 1 2 3\ng SecondGroup\nf 1 3 4\n",
    );
    assert_eq!(
        data.names,
        [(0, "FirstGroup".to_owned()), (1, "SecondGroup".to_owned())]
    );
}

#[test]
fn vertex_normal_records_and_faces_with_normals() {
    let data = obj("vn 0 0 1\nvn 0.707 0 -0.707\nvn 1 2 3\n");
    assert!(data.normals.is_none(), "no face: nothing smooth");
    let text = "v 0 1 0\nv -1 0 0\nv 1 0 0\nvn -1 0 0\nvn 1 0 0\nvn 0 1 0\nf 1//3 2//1 3//2\nf 1/0/3 2/102/1 3/14/2\n";
    let data = obj(text);
    let (normals, corners) = data.normals.unwrap();
    assert_eq!(normals[1], point("1", "0", "0"));
    assert_eq!(normals[2], point("0", "1", "0"));
    // Both faces: n1 = normals[3], n2 = normals[1], n3 = normals[2] (1-based in the file).
    assert_eq!(corners, [Some([2, 0, 1]), Some([2, 0, 1])]);
    assert_eq!(data.triangles, [[0, 1, 2], [0, 1, 2]]);
    // Negative indices count back from what is read so far.
    let data = obj("v 0 1 0\nv -1 0 0\nv 1 0 0\nf -3 -2 -1\n");
    assert_eq!(data.triangles, [[0, 1, 2]]);
}

fn json(toml: &str) -> serde_json::Value {
    let input = Input::from_toml(toml, "mesh.toml").unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap()).unwrap()
}

#[test]
fn a_smooth_triangle_interpolates_its_normal() {
    // The book's smooth triangle p1 (0, 1, 0), p2 (−1, 0, 0), p3 (1, 0, 0) with normals
    // n1 (0, 1, 0), n2 (−1, 0, 0), n3 (1, 0, 0); the ray from (−0.2, 0.3, −2) along z meets
    // it at u = 0.45, v = 0.25, where the normal is (−0.5547, 0.83205, 0).
    let v = json(
        "[object]\nshape = \"mesh\"\nvertices = [[0, 1, 0], [-1, 0, 0], [1, 0, 0]]\nfaces = [[1, 2, 3]]\n\
         normals = [[0, 1, 0], [-1, 0, 0], [1, 0, 0]]\n[ray]\norigin = [-0.2, 0.3, -2]\ndirection = [0, 0, 1]\n",
    );
    let hit = &v["hits"][0];
    assert_eq!(hit["barycentric"][0]["exact"], "9/20");
    assert_eq!(hit["barycentric"][1]["exact"], "1/4");
    assert_eq!(hit["triangle"], 0);
    // n = n2·u + n3·v + n1·(1 − u − v) = (−0.45 + 0.25, 0.3, 0) = (−0.2, 0.3, 0),
    // normalised (−2, 3, 0)/√13.
    assert_eq!(hit["normal_object"][0]["exact"], "-2*sqrt(13)/13");
    assert_eq!(hit["normal_object"][1]["exact"], "3*sqrt(13)/13");
    let n = hit["normal_object"][0]["value"].as_f64().unwrap();
    assert!((n + 0.5547).abs() < 1e-4);
    assert_eq!(v["triangles"], 1);
    assert_eq!(v["box_hit"], true);
}

#[test]
fn a_flat_mesh_gives_its_box_the_triangles_tested_and_the_hit() {
    // A tetrahedron scaled by 2; the ray x = 0, y = 1/4 along z (object space) meets the
    // face z = 0 at t = 5 (u = v = 3/8), the face x + y + z = 1 at t = 13/2, and is
    // parallel to the face y = 0.
    let v = json(
        "[object]\nshape = \"mesh\"\nvertices = [[0, 1, 0], [-1, 0, 0], [1, 0, 0], [0, 0, 1]]\n\
         faces = [[1, 2, 3], [1, 3, 4], [1, 4, 2], [2, 4, 3]]\nscale = 2\n\
         [ray]\norigin = [0, 0.5, -5]\ndirection = [0, 0, 1]\n",
    );
    assert_eq!(v["triangles"], 4);
    assert_eq!(v["bounding_box"]["min"][0]["exact"], "-1");
    assert_eq!(v["bounding_box"]["max"][2]["exact"], "1");
    let tested = v["tested"].as_array().unwrap();
    assert_eq!(tested.len(), 4);
    assert_eq!(tested[0]["t"]["exact"], "5");
    assert_eq!(tested[0]["u"]["exact"], "3/8");
    assert_eq!(tested[1]["t"]["exact"], "13/2");
    assert_eq!(tested[3]["det"]["exact"], "0");
    assert_eq!(v["first_hit"], 0);
    assert_eq!(v["hits"][0]["t"]["exact"], "5");
    // e2 × e1 of the face z = 0: (1, −1, 0) × (−1, −1, 0) = (0, 0, −2).
    assert_eq!(v["hits"][0]["normal_object"][2]["exact"], "-1");
}

/// A random mesh of `n` triangles with small integer coordinates (none degenerate).
fn random_mesh(rng: &mut SplitMix64, n: usize) -> MeshData {
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let c = |rng: &mut SplitMix64| Exact::from(rng.below(21) as i64 - 10);
    while triangles.len() < n {
        let p: [Vec3<Exact>; 3] = std::array::from_fn(|_| Vec3::new(c(rng), c(rng), c(rng)));
        if p[1].sub(&p[0]).cross(&p[2].sub(&p[0])).is_zero() {
            continue;
        }
        let k = vertices.len() as u32;
        vertices.extend(p);
        triangles.push([k, k + 1, k + 2]);
    }
    MeshData {
        vertices,
        triangles,
        normals: None,
        names: Vec::new(),
        source: None,
    }
}

#[test]
fn the_hierarchy_finds_what_brute_force_finds_exactly_and_in_f64() {
    let mut rng = SplitMix64::new(20261224);
    let (mut compared, mut met) = (0, 0);
    for _ in 0..12 {
        let n = 20 + rng.below(180) as usize;
        let mesh = Mesh::new(random_mesh(&mut rng, n)).unwrap();
        let f64_mesh: Mesh<f64> = mesh.map_scalars(&|x: &Exact| x.to_f64());
        for _ in 0..10 {
            let c = |rng: &mut SplitMix64| Exact::from(rng.below(41) as i64 - 20);
            let origin = Vec3::new(c(&mut rng), c(&mut rng), c(&mut rng));
            let target = Vec3::new(c(&mut rng), c(&mut rng), c(&mut rng));
            let direction = target.sub(&origin);
            if direction.is_zero() {
                continue;
            }
            let ray = Ray { origin, direction };
            let mut hits = Hits::new();
            mesh.intersect::<Silent>(&ray, Formulas::Textbook, &mut hits)
                .unwrap();
            let first = hits
                .iter()
                .find(|h| h.t.sign() == std::cmp::Ordering::Greater);
            let brute = brute_force(&mesh, &ray, Formulas::Textbook).unwrap();
            assert_eq!(
                first.map(|h| (&h.t, h.face)),
                brute.as_ref().map(|h| (&h.t, h.face))
            );
            met += usize::from(first.is_some());
            // f64: the same triangle and t within rounding (widened boxes cull nothing).
            let ray64 = Ray {
                origin: Vec3::new(
                    ray.origin.x.to_f64(),
                    ray.origin.y.to_f64(),
                    ray.origin.z.to_f64(),
                ),
                direction: Vec3::new(
                    ray.direction.x.to_f64(),
                    ray.direction.y.to_f64(),
                    ray.direction.z.to_f64(),
                ),
            };
            let mut hits64 = Hits::new();
            f64_mesh
                .intersect::<Silent>(&ray64, Formulas::Stable, &mut hits64)
                .unwrap();
            let first64 = hits64.iter().find(|h| h.t > 0.0);
            let brute64 = brute_force(&f64_mesh, &ray64, Formulas::Stable).unwrap();
            assert_eq!(first64.map(|h| h.face), brute64.as_ref().map(|h| h.face));
            if let (Some(a), Some(b)) = (first64, &brute) {
                assert!((a.t - b.t.to_f64()).abs() < 1e-9 * (1.0 + a.t.abs()));
            }
            compared += 1;
        }
    }
    assert!(compared >= 100 && met >= 20, "{compared} rays, {met} hits");
}

fn error_of(toml: &str) -> String {
    match Input::from_toml(toml, "mesh.toml") {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted: {toml}"),
    }
}

#[test]
fn bad_meshes_are_refused_at_their_place() {
    let ray = "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    let e = error_of(&format!(
        "[object]\nshape = \"mesh\"\nvertices = [[0, 1, 0], [-1, 0, 0], [1, 0, 0]]\nfaces = [[1, 2, 4]]\n{ray}"
    ));
    assert!(
        e.contains("mesh.toml:4:") && e.contains("vertex 4 is out of range"),
        "{e}"
    );
    let e = error_of(&format!(
        "[object]\nshape = \"mesh\"\nvertices = [[0, 0, 0], [1, 1, 1], [2, 2, 2]]\nfaces = [[1, 2, 3]]\n{ray}"
    ));
    assert!(e.contains("one line"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("bad.obj");
    std::fs::write(&model, "v 0 1 0\nv -1 0 0\nv 1 x 0\nf 1 2 3\n").unwrap();
    let problem = dir.path().join("p.toml");
    let toml = format!("[object]\nshape = \"mesh\"\nfile = \"bad.obj\"\n{ray}");
    let e = Input::from_toml(&toml, problem.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad.obj:3:5: ") && e.contains("\"x\""), "{e}");
    std::fs::write(&model, "v 0 1 0\nv -1 0 0\nv 1 0 0\nf 1 2 9\n").unwrap();
    let e = Input::from_toml(&toml, problem.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.obj:4:7: ") && e.contains("vertex index 9 is out of range"),
        "{e}"
    );
    let missing = format!("[object]\nshape = \"mesh\"\nfile = \"none.obj\"\n{ray}");
    let e = Input::from_toml(&missing, problem.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("none.obj") && e.contains("cannot read"), "{e}");
    // Over a million triangles: refused at the face that passes the limit.
    let mut big = String::from("v 0 1 0\nv -1 0 0\nv 1 0 0\n");
    big.push_str(&"f 1 2 3\n".repeat(1_000_001));
    std::fs::write(&model, big).unwrap();
    let e = Input::from_toml(&toml, problem.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("more than 1000000 triangles"), "{e}");
}

#[test]
fn a_mesh_from_its_obj_file_is_solved_and_drawn() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("pyramid.obj"),
        "# a pyramid\nmtllib p.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 1.5 0\nvt 0 0\ng base\nf 1 2 3 4\ng sides\nf 1/1 5/1 2/1\nf 2 5 3\nf 3 5 4\nf 4 5 1\n",
    )
    .unwrap();
    let problem = dir.path().join("p.toml");
    let toml = "[[objects]]\nname = \"pyramide\"\nshape = \"mesh\"\nfile = \"pyramid.obj\"\n\
                [[lights]]\nposition = [-5, 8, -6]\n\
                [camera]\nfrom = [0, 2, -5]\nto = [0, 0.5, 0]\nup = [0, 1, 0]\nfov = 60\nsize = [40, 30]\npixel = [20, 15]\n";
    std::fs::write(&problem, toml).unwrap();
    let input = Input::from_toml(toml, problem.to_str().unwrap()).unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let md = raysteps::document::render_input_text(&input, &options).unwrap();
    assert!(md.contains("6 triangles on 5 vertices"), "{md}");
    assert!(
        md.contains("(2 lines of the model that are not geometry were ignored.)"),
        "{md}"
    );
    assert!(md.contains("(sides)"), "{md}");
    let image = raysteps::document::CameraImage::of(&input, &options)
        .unwrap()
        .image();
    // The pyramid fills the middle of the image, lit.
    let centre = image.pixel(20, 16);
    assert!(centre.iter().any(|&c| c > 30), "{centre:?}");
    assert_eq!(image.pixel(0, 0), [0, 0, 0]);
}

#[test]
fn from_inside_a_closed_mesh_the_hit_worked_is_the_one_ahead() {
    // An octahedron |x| + |y| + |z| = 1 and a ray from (0.1, 0.1, 0.1) along z: the face
    // x + y + z = 1 (triangle 1) at t = 7/10 ahead, the face x + y − z = 1 (triangle 4) at
    // t = −9/10 behind.
    let toml = "[object]\nshape = \"mesh\"\n\
        vertices = [[0, 1, 0], [1, 0, 0], [0, 0, 1], [-1, 0, 0], [0, 0, -1], [0, -1, 0]]\n\
        faces = [[1, 3, 2], [1, 4, 3], [1, 5, 4], [1, 2, 5], [6, 2, 3], [6, 3, 4], [6, 4, 5], [6, 5, 2]]\n\
        [ray]\norigin = [0.1, 0.1, 0.1]\ndirection = [0, 0, 1]\n";
    let v = json(toml);
    let ts: Vec<&str> = v["hits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|h| h["t"]["exact"].as_str().unwrap())
        .collect();
    assert_eq!(ts, ["-9/10", "7/10"]);
    assert_eq!(v["first_hit"], 1);
    assert_eq!(v["hits"][1]["triangle"], 0);
    let md = crate::common::lit::document(toml);
    let said = crate::common::lit::say("mesh_hit").replace("NUMBER", "1");
    assert!(md.contains(&said), "{md}");
}

/// The statement of a mesh problem in Markdown, English.
fn statement(toml: &str) -> String {
    let input = Input::from_toml(toml, "mesh.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let md = raysteps::document::render_input_text(&input, &options).unwrap();
    md.split("## (a)").next().unwrap().to_owned()
}

#[test]
fn a_teaching_mesh_is_listed_in_its_statement_and_a_large_one_is_not() {
    // A handout must be solvable from the page: the tetrahedron's four vertices and four
    // faces, numbered from 1 as the correction's table numbers them, in the file's order.
    let md = statement(
        "[object]\nshape = \"mesh\"\nvertices = [[0, 1, 0], [-1, 0, 0], [1, 0, 0], [0, 0, 1]]\n\
         faces = [[1, 2, 3], [1, 3, 4], [1, 4, 2], [2, 4, 3]]\n\
         [ray]\norigin = [0, 0.5, -5]\ndirection = [0, 0, 1]\n",
    );
    assert!(md.contains("4 vertices listed below"), "{md}");
    for (k, v) in [
        "0,\\; 1,\\; 0",
        "-1,\\; 0,\\; 0",
        "1,\\; 0,\\; 0",
        "0,\\; 0,\\; 1",
    ]
    .iter()
    .enumerate()
    {
        assert!(
            md.contains(&format!("$V_{{{}}} = \\left({v}\\right)$", k + 1)),
            "{md}"
        );
    }
    assert!(
        md.contains("triangle 1 (1, 2, 3); triangle 2 (1, 3, 4); triangle 3 (1, 4, 2); triangle 4 (2, 4, 3)."),
        "{md}"
    );
    assert!(!md.contains("normals at its vertices"), "{md}");
    // 17 triangles (a fan from the origin to points on the line y = 1): more than the correction's table shows, not
    // listed; the statement says where the vertices are.
    let ring: Vec<String> = (0..18).map(|k| format!("[{k}, 1, 0]")).collect();
    let faces: Vec<String> = (2..19).map(|k| format!("[1, {k}, {}]", k + 1)).collect();
    let md = statement(&format!(
        "[object]\nshape = \"mesh\"\nvertices = [[0, 0, 0], {}]\nfaces = [{}]\n\
         [ray]\norigin = [0, 5, 0]\ndirection = [0, -1, 0]\n",
        ring.join(", "),
        faces.join(", ")
    ));
    assert!(
        md.contains("17 triangles on 19 vertices given in the problem file"),
        "{md}"
    );
    assert!(!md.contains("$V_{1}"), "{md}");
}

#[test]
fn faces_with_and_without_normals_keep_each_their_own() {
    // Two faces of one square: the first gives a normal at each corner, the second none,
    // the third normals at two corners only (read flat, its line named).
    let data = obj(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0.6 0 0.8\n\
         f 1//1 2//2 3//1\nf 1 3 4\nf 1//1 3 4//2\n",
    );
    let (_, corners) = data.normals.clone().unwrap();
    assert_eq!(corners, [Some([0, 1, 0]), None, None]);
    assert_eq!(data.source.as_ref().unwrap().partial_normals, [9]);
    assert_eq!(data.source.as_ref().unwrap().lines, [7, 8, 9]);
    let mesh = Mesh::new(data).unwrap();
    // The flat face's normal is its own, e2 × e1 of (1, 1, 0), (0, 1, 0): (0, 0, −1).
    let flat = mesh
        .normal_at(
            &point("1/4", "3/4", "0"),
            Some(raysteps::geometry::shape::Face(1)),
            Formulas::Textbook,
        )
        .unwrap();
    assert_eq!(flat, point("0", "0", "-1"));
    // The smooth face at its corner 2 has that corner's normal (0.6, 0, 0.8).
    let smooth = mesh
        .normal_at(
            &point("1", "0", "0"),
            Some(raysteps::geometry::shape::Face(0)),
            Formulas::Textbook,
        )
        .unwrap();
    assert_eq!(smooth, point("3/5", "0", "4/5"));
}

#[test]
fn a_byte_order_mark_is_skipped() {
    let data = obj("\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    assert_eq!(data.vertices.len(), 3);
    assert_eq!(data.vertices[0], point("0", "0", "0"));
}

#[test]
fn an_obj_faces_error_names_the_obj_file_and_its_line() {
    // The second face (line 5) has its corners on one line: named at its own line of the
    // model, not at the problem file's `file =` and not by a fan-triangle number.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("degen.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n",
    )
    .unwrap();
    let problem = dir.path().join("p.toml");
    let toml = "[object]\nshape = \"mesh\"\nfile = \"degen.obj\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    let e = Input::from_toml(toml, problem.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("degen.obj:5:1: ") && e.contains("one line"),
        "{e}"
    );
    assert!(!e.contains("p.toml"), "{e}");
}

#[test]
fn a_model_outside_the_problems_folder_is_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let inner = dir.path().join("class");
    std::fs::create_dir(&inner).unwrap();
    std::fs::write(dir.path().join("secret.obj"), "v 0 0 0\n").unwrap();
    std::fs::write(
        inner.join("fine.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    )
    .unwrap();
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(dir.path().join("secret.obj"), inner.join("link.obj")).unwrap();
        std::os::unix::fs::symlink("/nowhere/at/all.obj", inner.join("dangling.obj")).unwrap();
        std::os::unix::fs::symlink(inner.join("fine.obj"), inner.join("inside.obj")).unwrap();
    }
    let problem = inner.join("p.toml");
    let refusal = |file: &str| {
        let toml = format!(
            "[object]\nshape = \"mesh\"\nfile = \"{file}\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n"
        );
        Input::from_toml(&toml, problem.to_str().unwrap()).map(|_| ())
    };
    let mut refused = vec![
        "../secret.obj",
        "../nothing-here.obj",
        "/etc/passwd",
        "/no/such.obj",
    ];
    if cfg!(unix) {
        refused.extend(["link.obj", "dangling.obj"]);
    }
    for file in refused {
        let e = refusal(file).unwrap_err().to_string();
        // One sentence whether or not the file exists: nothing read, nothing learnt.
        assert!(
            e.contains("must be a file in the problem file's folder or below it"),
            "{file}: {e}"
        );
        assert!(
            !e.contains("cannot read") && !e.contains("not a decimal"),
            "{file}: {e}"
        );
    }
    refusal("fine.obj").unwrap();
    refusal("./fine.obj").unwrap();
    if cfg!(unix) {
        refusal("inside.obj").unwrap();
    }
}

#[test]
fn obj_names_are_text_in_every_format() {
    // Blender's default name, TeX that would run, Markdown's HTML, and a terminal's escape
    // sequence: each shown as the text it is.
    let dir = tempfile::tempdir().unwrap();
    let hostile = "Cube_Cube.001 x\\def\\a{\\a\\a}\\a <script>alert(1)</script> \u{1b}[2J #%&$";
    std::fs::write(
        dir.path().join("we_ird_#%&.obj"),
        format!("o {hostile}\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n"),
    )
    .unwrap();
    let problem = dir.path().join("p.toml");
    let toml = "[object]\nshape = \"mesh\"\nfile = \"we_ird_#%&.obj\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    let input = Input::from_toml(toml, problem.to_str().unwrap()).unwrap();
    let render = |format| {
        let options = raysteps::document::Options {
            lang: Some(raysteps::problem::Lang::En),
            figure: false,
            ..raysteps::document::Options::new(format)
        };
        raysteps::document::render_input_text(&input, &options).unwrap()
    };
    let tex = render(raysteps::document::Format::Latex);
    assert!(tex.contains("Cube\\_Cube.001"), "{tex}");
    assert!(tex.contains("we\\_ird\\_\\#\\%\\&.obj"), "{tex}");
    assert!(
        !tex.contains("\\def\\a") && !tex.contains('\u{1b}'),
        "{tex}"
    );
    let md = render(raysteps::document::Format::Markdown);
    assert!(
        !md.contains("<script>") && md.contains("&lt;script&gt;"),
        "{md}"
    );
    assert!(!md.contains('\u{1b}') && md.contains("\\u{1b}"), "{md}");
    assert!(md.contains("Cube\\_Cube.001"), "{md}");
}

#[test]
fn a_smooth_meshs_normal_that_vanishes_is_said_so_not_called_an_apex() {
    // Corner normals n1 = (0, 0, 1), n2 = n3 = (0, 0, −1): at u = v = 1/4 the interpolated
    // normal n2/4 + n3/4 + n1/2 is zero (by hand). The ray along z through (1, 1, 0) meets
    // the triangle (0, 0, 0), (4, 0, 0), (0, 4, 0) there.
    let toml = "[object]\nshape = \"mesh\"\nvertices = [[0, 0, 0], [4, 0, 0], [0, 4, 0]]\nfaces = [[1, 2, 3]]\n\
                normals = [[0, 0, 1], [0, 0, -1], [0, 0, -1]]\n[ray]\norigin = [1, 1, -5]\ndirection = [0, 0, 1]\n";
    let input = Input::from_toml(toml, "zero.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let md = raysteps::document::render_input_text(&input, &options).unwrap();
    assert!(
        md.contains("The mesh's interpolated normal is zero at the point, on triangle 1 at $(u,\\; v) = \\left(\\frac{1}{4},\\; \\frac{1}{4}\\right)$"),
        "{md}"
    );
    assert!(!md.contains("apex"), "{md}");
}

/// A model named by many objects is read, built and converted once: the 32 objects of a
/// scene share one copy of its triangles and hierarchy, exactly and in f64 (#44 item 5:
/// each held its own, 1.2 GB for 32 × 100,000 triangles).
#[test]
fn a_model_named_by_many_objects_is_built_and_converted_once() {
    use raysteps::geometry::shape::AnyShape;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("m.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n",
    )
    .unwrap();
    let mut toml = String::new();
    for k in 0..32 {
        toml +=
            &format!("[[objects]]\nshape = \"mesh\"\nfile = \"m.obj\"\ntranslate = [{k}, 0, 0]\n");
    }
    toml += "[ray]\norigin = [0.2, 0.2, -5]\ndirection = [0, 0, 1]\n";
    let problem = dir.path().join("p.toml");
    let Input::Scene(scene) = Input::from_toml(&toml, problem.to_str().unwrap()).unwrap() else {
        panic!("a scene")
    };
    let meshes: Vec<&Mesh> = scene
        .objects
        .iter()
        .map(|o| match &o.shape {
            AnyShape::Mesh(m) => m,
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(meshes.len(), 32);
    let f64s: Vec<Mesh<f64>> = meshes.iter().map(|m| m.in_precision::<f64>()).collect();
    for k in 1..32 {
        assert!(std::sync::Arc::ptr_eq(
            &meshes[0].vertices,
            &meshes[k].vertices
        ));
        assert!(std::sync::Arc::ptr_eq(&meshes[0].nodes, &meshes[k].nodes));
        assert!(std::sync::Arc::ptr_eq(&f64s[0].vertices, &f64s[k].vertices));
        assert!(std::sync::Arc::ptr_eq(&f64s[0].nodes, &f64s[k].nodes));
    }
    // The shared f64 mesh is the mesh rounded: its vertices are the exact ones' nearest.
    for (e, f) in meshes[0].vertices.iter().zip(f64s[0].vertices.iter()) {
        assert_eq!([e.x.to_f64(), e.y.to_f64(), e.z.to_f64()], [f.x, f.y, f.z]);
    }
}

/// An obj file with more vertices or normals than raysteps reads is refused at the line
/// that passes the limit, before the rest is read (#44 item 5: an 11.7 M-vertex model ran
/// to the memory limit and blamed exact arithmetic).
#[test]
fn a_model_past_its_points_is_refused_at_the_line_that_passes_them() {
    use raysteps::geometry::shape::mesh::MAX_POINTS;
    for keyword in ["v", "vn"] {
        let mut text = String::with_capacity(12 * (MAX_POINTS + 2));
        for k in 0..=MAX_POINTS {
            text += &format!("{keyword} 0 0 {k}\n");
        }
        let e = read_obj(&text, "big.obj", "big.obj")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with(&format!("big.obj:{}:1: ", MAX_POINTS + 1)),
            "{e}"
        );
        assert!(e.contains(&format!("more than {MAX_POINTS}")), "{e}");
    }
}

/// Ties between triangles (#39 sentence 3): a ray down onto a 2 × 2 grid of unit squares,
/// each cut along its diagonal, at every point of the half-unit lattice. Which triangles
/// hold the point is counted by hand (integers in halves), and the correction names the
/// others tied at the same t and keeps the lowest-numbered, in exact, f64 and f32; a
/// point inside one triangle has no tie sentence.
#[test]
fn triangles_tied_at_one_t_are_named_and_the_lowest_is_kept() {
    // Faces: for each square (i, j), its lower triangle (below the diagonal), then its upper.
    let vertex = |i: i64, j: i64| 1 + (j * 3 + i) as usize;
    let mut faces = Vec::new();
    let mut holds: Vec<Box<dyn Fn(i64, i64) -> bool>> = Vec::new();
    for j in 0..2 {
        for i in 0..2 {
            faces.push(format!(
                "[{}, {}, {}]",
                vertex(i, j),
                vertex(i + 1, j),
                vertex(i + 1, j + 1)
            ));
            // In halves: x, y in [2i, 2i + 2] × [2j, 2j + 2] and y − 2j ≤ x − 2i.
            holds.push(Box::new(move |x, y| {
                (2 * i..=2 * i + 2).contains(&x)
                    && (2 * j..=2 * j + 2).contains(&y)
                    && y - 2 * j <= x - 2 * i
            }));
            faces.push(format!(
                "[{}, {}, {}]",
                vertex(i, j),
                vertex(i + 1, j + 1),
                vertex(i, j + 1)
            ));
            holds.push(Box::new(move |x, y| {
                (2 * i..=2 * i + 2).contains(&x)
                    && (2 * j..=2 * j + 2).contains(&y)
                    && y - 2 * j >= x - 2 * i
            }));
        }
    }
    let vertices: Vec<String> = (0..3)
        .flat_map(|j| (0..3).map(move |i| format!("[{i}, {j}, 0]")))
        .collect();
    for x in 0..=4i64 {
        for y in 0..=4i64 {
            let holding: Vec<usize> = (0..8).filter(|&k| holds[k](x, y)).map(|k| k + 1).collect();
            let toml = format!(
                "[object]\nshape = \"mesh\"\nvertices = [{}]\nfaces = [{}]\n[ray]\norigin = [{}, {}, 5]\ndirection = [0, 0, -1]\n",
                vertices.join(", "),
                faces.join(", "),
                x as f64 / 2.0,
                y as f64 / 2.0
            );
            let input = Input::from_toml(&toml, "mesh.toml").unwrap();
            for precision in [
                raysteps::document::Precision::Exact,
                raysteps::document::Precision::F64,
                raysteps::document::Precision::F32,
            ] {
                let options = raysteps::document::Options {
                    lang: Some(raysteps::problem::Lang::En),
                    figure: false,
                    precision,
                    ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
                };
                let md = raysteps::document::render_input_text(&input, &options).unwrap();
                let kept = holding[0];
                assert!(
                    md.contains(&format!("is on triangle {kept},")),
                    "({x}, {y}) {precision:?}: {holding:?}\n{md}"
                );
                let others: Vec<String> = holding[1..].iter().map(usize::to_string).collect();
                let sentence = match others.len() {
                    0 => None,
                    1 => Some(format!("meets triangle {} at the same", others[0])),
                    _ => Some(format!("meets triangles {} at the same", others.join(", "))),
                };
                match sentence {
                    None => assert!(!md.contains("also meets"), "({x}, {y}) {precision:?}\n{md}"),
                    Some(s) => {
                        assert!(md.contains(&s), "({x}, {y}) {precision:?}: {s}\n{md}");
                        assert!(
                            md.contains(&format!("keeps the lower-numbered, triangle {kept}."))
                                || md.contains(&format!(
                                    "keeps the lowest-numbered, triangle {kept}."
                                )),
                            "{md}"
                        );
                    }
                }
            }
        }
    }
}
