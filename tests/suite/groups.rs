//! Groups and instances (#32): The Ray Tracer Challenge's chapter 14 scenarios (a point
//! and a normal through nested groups, a transformed group intersected), models placed
//! twice, and bad trees refused at their place.

use raysteps::problem::Input;

fn json(toml: &str) -> serde_json::Value {
    let input = Input::from_toml(toml, "groups.toml").unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Json);
    serde_json::from_str(&raysteps::document::render_input_text(&input, &options).unwrap()).unwrap()
}

/// A matrix of the JSON as f64 rows.
fn matrix(v: &serde_json::Value) -> [[f64; 4]; 4] {
    std::array::from_fn(|r| std::array::from_fn(|c| v[r][c]["value"].as_f64().unwrap()))
}

/// g1 = rotation_y(π/2) holding g2 = scaling(2, 2, 2) holding s = translation(5, 0, 0).
const NESTED: &str = "[[objects]]\nname = \"g1\"\nshape = \"group\"\nrotate = [0, 90, 0]\n\
    [[objects.children]]\nname = \"g2\"\nshape = \"group\"\nscale = 2\n\
    [[objects.children.children]]\nname = \"s\"\nshape = \"sphere\"\ntranslate = [5, 0, 0]\n";

#[test]
fn converting_a_point_and_a_normal_through_nested_groups() {
    let v = json(&format!(
        "{NESTED}[ray]\norigin = [-2, 0, -10]\ndirection = [0, 0, 1]\n"
    ));
    let s = &v["objects"][0];
    assert_eq!(s["path"], serde_json::json!(["g1", "g2", "s"]));
    // world_to_object(s, point(−2, 0, −10)) = point(0, 0, −1).
    let m = matrix(&s["world_to_object"]);
    let p = [-2.0, 0.0, -10.0, 1.0];
    let q: Vec<f64> = (0..3)
        .map(|r| (0..4).map(|c| m[r][c] * p[c]).sum())
        .collect();
    assert!(
        (q[0]).abs() < 1e-12 && q[1].abs() < 1e-12 && (q[2] + 1.0).abs() < 1e-12,
        "{q:?}"
    );
    // With g2 = scaling(1, 2, 3): normal_to_world(s, vector(√3/3, √3/3, √3/3)) =
    // vector(0.2857, 0.4286, −0.8571), the inverse transpose of the composed matrix,
    // normalised.
    let v123 = json(&format!(
        "{}[ray]\norigin = [-2, 0, -10]\ndirection = [0, 0, 1]\n",
        NESTED.replace("scale = 2", "scale = [1, 2, 3]")
    ));
    let m = matrix(&v123["objects"][0]["world_to_object"]);
    let k = 3f64.sqrt() / 3.0;
    let n: Vec<f64> = (0..3).map(|c| (0..3).map(|r| m[r][c] * k).sum()).collect();
    let length = n.iter().map(|x| x * x).sum::<f64>().sqrt();
    let n: Vec<f64> = n.iter().map(|x| x / length).collect();
    for (got, book) in n.iter().zip([0.2857, 0.4286, -0.8571]) {
        assert!((got - book).abs() < 1e-4, "{n:?}");
    }
    // The groups: g1 then g2, each with its composed matrix; g2's is Ry(90°)·Sc(2).
    assert_eq!(v["groups"][0]["path"], serde_json::json!(["g1"]));
    assert_eq!(v["groups"][1]["path"], serde_json::json!(["g1", "g2"]));
    let g2 = matrix(&v["groups"][1]["object_to_world"]);
    assert_eq!(g2[0], [0.0, 0.0, 2.0, 0.0]);
    assert_eq!(g2[2], [-2.0, 0.0, 0.0, 0.0]);
}

#[test]
fn intersecting_a_transformed_group() {
    // g = scaling(2, 2, 2) holding s = translation(5, 0, 0): the ray from (10, 0, −10)
    // along z meets the sphere of radius 2 about (10, 0, 0) at t = 8 and 12.
    let v = json(
        "[[objects]]\nname = \"g\"\nshape = \"group\"\nscale = 2\n\
         [[objects.children]]\nshape = \"sphere\"\ntranslate = [5, 0, 0]\n\
         [ray]\norigin = [10, 0, -10]\ndirection = [0, 0, 1]\n",
    );
    let ts: Vec<&str> = v["objects"][0]["hits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|h| h["t"]["exact"].as_str().unwrap())
        .collect();
    assert_eq!(ts, ["8", "12"]);
    assert_eq!(v["objects"][0]["path"], serde_json::json!(["g", "objet 1"]));
}

#[test]
fn a_model_placed_twice_is_two_objects_with_the_instances_names() {
    let v = json(
        "[[models]]\nname = \"chaise\"\nshape = \"group\"\n\
         [[models.children]]\nname = \"assise\"\nshape = \"cube\"\nscale = [1, 0.1, 1]\n\
         [[models.children]]\nname = \"dossier\"\nshape = \"cube\"\nscale = [1, 1, 0.1]\ntranslate = [0, 1, 1]\n\
         [[models]]\nname = \"boule\"\nshape = \"sphere\"\nscale = 0.5\n\
         [[objects]]\nname = \"chaise 1\"\nmodel = \"chaise\"\ntranslate = [2, 0, 0]\n\
         [[objects]]\nname = \"chaise 2\"\nmodel = \"chaise\"\ntranslate = [-2, 0, 0]\n\
         [[objects]]\nname = \"ballon\"\nmodel = \"boule\"\ntranslate = [0, 3, 0]\n\
         [ray]\norigin = [2, 0, -5]\ndirection = [0, 0, 1]\n",
    );
    let paths: Vec<&serde_json::Value> = v["objects"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| &o["path"])
        .collect();
    assert_eq!(paths.len(), 5);
    assert_eq!(*paths[0], serde_json::json!(["chaise 1", "assise"]));
    assert_eq!(*paths[3], serde_json::json!(["chaise 2", "dossier"]));
    // A model of one object: the instance is that object, under the instance's name.
    assert_eq!(*paths[4], serde_json::json!(["ballon"]));
    // M(object→world) = M(instance)·M(model)·M(object): the seat of chair 1 is
    // Tr(2, 0, 0)·Sc(1, 0.1, 1), of chair 2 Tr(−2, 0, 0)·Sc(1, 0.1, 1).
    let seat1 = matrix(&v["objects"][0]["object_to_world"]);
    let seat2 = matrix(&v["objects"][2]["object_to_world"]);
    assert_eq!(seat1[0], [1.0, 0.0, 0.0, 2.0]);
    assert_eq!(seat1[1], [0.0, 0.1, 0.0, 0.0]);
    assert_eq!(seat2[0], [1.0, 0.0, 0.0, -2.0]);
    let ball = matrix(&v["objects"][4]["object_to_world"]);
    assert_eq!(ball[1], [0.0, 0.5, 0.0, 3.0]);
    // The ray along z at x = 2 meets chair 1's seat (|y| ≤ 0.1 at y = 0) first.
    assert_eq!(v["first_hit"]["object"], 0);
    assert_eq!(v["groups"][0]["model"], "chaise");
}

#[test]
fn the_hexagon_example_is_twelve_objects_in_two_levels_of_groups() {
    let text = raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == "group")
        .unwrap()
        .1;
    let v = json(text);
    let objects = v["objects"].as_array().unwrap();
    assert_eq!(objects.len(), 12);
    assert_eq!(
        objects[0]["path"],
        serde_json::json!(["hexagone", "côté 1", "coin"])
    );
    // The corner of side 1 is the sphere of radius 1/4 about (0, 1/2, −1): the ray from
    // (0, 1/2, −4) along z meets it at z = −5/4, t = 11/4.
    assert_eq!(v["first_hit"]["object"], 0);
    assert_eq!(objects[0]["hits"][0]["t"]["exact"], "11/4");
    // Each instance is one group, the model's objects under it: the hexagon and its six
    // sides.
    assert_eq!(v["groups"].as_array().unwrap().len(), 7);
}

fn error_of(toml: &str) -> String {
    match Input::from_toml(toml, "groups.toml") {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted: {toml}"),
    }
}

#[test]
fn bad_trees_are_refused_at_their_place() {
    let ray = "[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    let e = error_of(&format!(
        "[[models]]\nname = \"a\"\nshape = \"group\"\n[[models.children]]\nmodel = \"a\"\n\
         [[objects]]\nmodel = \"a\"\n{ray}"
    ));
    assert!(
        e.contains("groups.toml:5:") && e.contains("contains itself"),
        "{e}"
    );
    let e = error_of(&format!("[[objects]]\nmodel = \"nowhere\"\n{ray}"));
    assert!(e.contains("no model named \"nowhere\""), "{e}");
    let e = error_of(&format!(
        "[[objects]]\nshape = \"group\"\nmaterial = {{ diffuse = 0.5 }}\n[[objects.children]]\nshape = \"sphere\"\n{ray}"
    ));
    assert!(
        e.contains("groups.toml:3:") && e.contains("no material"),
        "{e}"
    );
    let e = error_of(&format!(
        "[[objects]]\nshape = \"sphere\"\n[[objects.children]]\nshape = \"sphere\"\n{ray}"
    ));
    assert!(e.contains("only a group"), "{e}");
    // Two groups of one level with one name, at the top and inside a group (an instance
    // is a group too); two objects may share a name.
    let group = |name: &str| {
        format!(
            "[[objects]]\nname = \"{name}\"\nshape = \"group\"\n[[objects.children]]\nshape = \"sphere\"\n"
        )
    };
    let e = error_of(&format!("{}{}{ray}", group("g"), group("g")));
    assert!(
        e.contains("groups.toml:7:8:")
            && e.contains("\"g\" is given twice")
            && e.contains("line 2"),
        "{e}"
    );
    let e = error_of(&format!(
        "[[models]]\nname = \"m\"\nshape = \"sphere\"\n[[objects]]\nname = \"top\"\nshape = \"group\"\n\
         [[objects.children]]\nname = \"a\"\nmodel = \"m\"\n[[objects.children]]\nname = \"a\"\nshape = \"group\"\n\
         [[objects.children.children]]\nshape = \"cube\"\n{ray}"
    ));
    assert!(
        e.contains("groups.toml:11:8:") && e.contains("\"a\" is given twice"),
        "{e}"
    );
    assert!(
        raysteps::problem::Input::from_toml(
            &format!("[[objects]]\nname = \"o\"\nshape = \"sphere\"\n[[objects]]\nname = \"o\"\nshape = \"cube\"\n{ray}"),
            "groups.toml"
        )
        .is_ok()
    );
    // Nine levels.
    let mut deep = String::new();
    let mut table = String::from("objects");
    for _ in 0..9 {
        deep += &format!("[[{table}]]\nshape = \"group\"\n");
        table += ".children";
    }
    deep += &format!("[[{table}]]\nshape = \"sphere\"\n{ray}");
    let e = error_of(&deep);
    assert!(e.contains("nested more than 8 levels"), "{e}");
    // Thirty-three objects through a model placed eleven times.
    let mut many = String::from(
        "[[models]]\nname = \"trio\"\nshape = \"group\"\n\
         [[models.children]]\nshape = \"sphere\"\n[[models.children]]\nshape = \"cube\"\n[[models.children]]\nshape = \"sphere\"\n",
    );
    for k in 0..11 {
        many += &format!("[[objects]]\nmodel = \"trio\"\ntranslate = [{k}, 0, 0]\n");
    }
    many += ray;
    let e = error_of(&many);
    assert!(
        e.contains("place more than 32 objects") && e.contains("at most 32"),
        "{e}"
    );
}

#[test]
fn a_groups_box_is_its_childrens_boxes_carried_and_culls_what_the_ray_misses() {
    // A group translated by (0, 0, 5) holding a unit sphere scaled (2, 1, 1) and a cube
    // moved by (3, 0, 0): its box in its own space is x in [−2, 4], y and z in [−1, 1].
    // The ray along z at x = 10 misses it (x is parallel, 10 outside [−2, 4]): both are
    // culled, with no hit. At x = 3.5 it meets the box (t in [4, 6] along z).
    let scene = |x: &str| {
        format!(
            "[[objects]]\nname = \"g\"\nshape = \"group\"\ntranslate = [0, 0, 5]\n\
             [[objects.children]]\nshape = \"sphere\"\nscale = [2, 1, 1]\n\
             [[objects.children]]\nshape = \"cube\"\ntranslate = [3, 0, 0]\n\
             [[objects]]\nname = \"sol\"\nshape = \"plane\"\ntranslate = [0, -3, 0]\n\
             [ray]\norigin = [{x}, 0, 0]\ndirection = [0, 0, 1]\n"
        )
    };
    let v = json(&scene("10"));
    let g = &v["groups"][0];
    let corner = |k: &str| -> Vec<&str> {
        g["bounding_box"][k]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["exact"].as_str().unwrap())
            .collect()
    };
    assert_eq!(corner("min"), ["-2", "-1", "-1"]);
    assert_eq!(corner("max"), ["4", "1", "1"]);
    assert_eq!(g["box_hit"], false);
    assert!(v["objects"][0]["hits"].as_array().unwrap().is_empty());
    assert!(v["objects"][1]["hits"].as_array().unwrap().is_empty());
    let input = Input::from_toml(&scene("10"), "g.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
    };
    let md = raysteps::document::render_input_text(&input, &options).unwrap();
    let culled = crate::common::lit::say("object_culled").replace("GROUP", "g");
    assert_eq!(md.matches(&culled).count(), 2, "{md}");
    assert!(
        md.contains(&crate::common::lit::say("group_box_miss").replace("COUNT", "2")),
        "{md}"
    );
    // At x = 3.5: met, and the cube is hit.
    let v = json(&scene("3.5"));
    assert_eq!(v["groups"][0]["box_hit"], true);
    assert!(!v["objects"][1]["hits"].as_array().unwrap().is_empty());
    // An unbounded child (a plane in the group): no box, met.
    let v = json(
        "[[objects]]\nname = \"g\"\nshape = \"group\"\n[[objects.children]]\nshape = \"plane\"\n\
         [ray]\norigin = [0, 5, 0]\ndirection = [1, 0, 0]\n",
    );
    assert!(v["groups"][0]["bounding_box"].is_null());
    assert_eq!(v["groups"][0]["box_hit"], true);
}

#[test]
fn a_culled_object_is_never_one_the_ray_meets() {
    // Random trees of spheres and cubes under rotated, scaled, moved groups, and random
    // rays: every object under a group whose box the ray misses has no hit, solved in
    // full as if nothing were culled.
    let mut rng = raysteps::rng::SplitMix64::new(20261224);
    let mut culled = 0;
    for _ in 0..40 {
        let mut toml = String::new();
        let n = |rng: &mut raysteps::rng::SplitMix64, span: u64| {
            rng.below(2 * span + 1) as i64 - span as i64
        };
        for g in 0..2 {
            toml += &format!(
                "[[objects]]\nname = \"g{g}\"\nshape = \"group\"\nrotate = [{}, {}, {}]\ntranslate = [{}, {}, {}]\n",
                15 * n(&mut rng, 6),
                15 * n(&mut rng, 6),
                15 * n(&mut rng, 6),
                n(&mut rng, 6),
                n(&mut rng, 6),
                n(&mut rng, 6)
            );
            for _ in 0..2 {
                let shape = if rng.below(2) == 0 { "sphere" } else { "cube" };
                toml += &format!(
                    "[[objects.children]]\nshape = \"{shape}\"\nscale = [{}, {}, {}]\nrotate = [0, {}, 0]\ntranslate = [{}, {}, {}]\n",
                    1 + rng.below(3),
                    1 + rng.below(3),
                    1 + rng.below(3),
                    15 * n(&mut rng, 6),
                    n(&mut rng, 4),
                    n(&mut rng, 4),
                    n(&mut rng, 4)
                );
            }
        }
        toml += &format!(
            "[ray]\norigin = [{}, {}, {}]\ndirection = [{}, {}, {}]\n",
            n(&mut rng, 12),
            n(&mut rng, 12),
            n(&mut rng, 12),
            1 + rng.below(3),
            n(&mut rng, 2),
            n(&mut rng, 2)
        );
        let v = json(&toml);
        for (g, group) in v["groups"].as_array().unwrap().iter().enumerate() {
            if group["box_hit"] == true {
                continue;
            }
            for k in group["objects"].as_array().unwrap() {
                let k = k.as_u64().unwrap() as usize;
                culled += 1;
                assert!(
                    v["objects"][k]["hits"].as_array().unwrap().is_empty(),
                    "group {g} culls object {k}, which the ray meets:\n{toml}"
                );
            }
        }
    }
    assert!(culled >= 10, "{culled} culled objects");
}

#[test]
fn a_shadow_ray_is_met_by_the_boxes_and_shadowed_as_by_every_object() {
    // Worked by hand: the ray (0, 1, −5) + (0, −1, 5)t meets the floor y = 0 at t = 1, at
    // P = (0, 0, 0); the light is at (0, 10, 0), the shadow line x = z = 0. A group moved to
    // (10, 5, 10) has the box x in [9, 11]: the line misses it, its sphere is not tested.
    // Moved to (0, 5, 0) instead, its box holds the line and its sphere, met at u = 2/5
    // and 3/5, stands between the point and the light.
    let scene = |at: &str| {
        format!(
            "[[objects]]\nname = \"sol\"\nshape = \"plane\"\nmaterial = {{ colour = [1, 1, 1] }}\n\
             [[objects]]\nname = \"loin\"\nshape = \"group\"\ntranslate = [{at}]\n\
             [[objects.children]]\nshape = \"sphere\"\n\
             [[lights]]\nposition = [0, 10, 0]\n\
             [ray]\norigin = [0, 1, -5]\ndirection = [0, -1, 5]\n"
        )
    };
    let v = json(&scene("10, 5, 10"));
    let light = &v["shading"]["lights"][0];
    assert_eq!(light["culled_groups"], serde_json::json!([0]));
    assert_eq!(light["shadowed"], false);
    let v = json(&scene("0, 5, 0"));
    let light = &v["shading"]["lights"][0];
    assert_eq!(light["culled_groups"], serde_json::json!([]));
    assert_eq!(light["shadowed"], true);
    let md = {
        let input = Input::from_toml(&scene("10, 5, 10"), "g.toml").unwrap();
        let options = raysteps::document::Options {
            lang: Some(raysteps::problem::Lang::En),
            figure: false,
            ..raysteps::document::Options::new(raysteps::document::Format::Markdown)
        };
        raysteps::document::render_input_text(&input, &options).unwrap()
    };
    let said = crate::common::lit::say("shadow_box_culled_one").replace("GROUP", "loin");
    assert!(md.contains(&said), "{md}");

    // Random groups over a floor, lit: each light is hidden exactly when some object,
    // met alone by the shadow ray P + u(L − P) as a one-object problem, has a root in
    // (0, 1); the boxes cull only objects that have none.
    use raysteps::exact::Exact;
    use raysteps::problem::{Problem, Ray};
    let mut rng = raysteps::rng::SplitMix64::new(20261225);
    let n = |rng: &mut raysteps::rng::SplitMix64, span: u64| {
        rng.below(2 * span + 1) as i64 - span as i64
    };
    let (mut lights, mut culls) = (0, 0);
    for _ in 0..24 {
        let mut toml = String::from(
            "[[objects]]\nshape = \"plane\"\ntranslate = [0, -3, 0]\nmaterial = { colour = [1, 1, 1] }\n",
        );
        for g in 0..2 {
            toml += &format!(
                "[[objects]]\nname = \"g{g}\"\nshape = \"group\"\nrotate = [0, {}, 0]\ntranslate = [{}, {}, {}]\n",
                90 * n(&mut rng, 2),
                n(&mut rng, 5),
                n(&mut rng, 2),
                n(&mut rng, 5)
            );
            for _ in 0..2 {
                let shape = if rng.below(2) == 0 { "sphere" } else { "cube" };
                toml += &format!(
                    "[[objects.children]]\nshape = \"{shape}\"\nscale = [{}, 1, {}]\ntranslate = [{}, {}, {}]\n",
                    1 + rng.below(2),
                    1 + rng.below(2),
                    n(&mut rng, 2),
                    n(&mut rng, 1),
                    n(&mut rng, 2)
                );
            }
        }
        toml += &format!(
            "[[lights]]\nposition = [{}, 8, {}]\n[[lights]]\nposition = [{}, 4, {}]\n\
             [ray]\norigin = [{}, 6, -12]\ndirection = [{}, -3, 6]\n",
            n(&mut rng, 8),
            n(&mut rng, 8),
            n(&mut rng, 8),
            n(&mut rng, 8),
            n(&mut rng, 3),
            n(&mut rng, 2)
        );
        let Input::Scene(scene) = Input::from_toml(&toml, "g.toml").unwrap() else {
            panic!("a scene");
        };
        let s = raysteps::solve::scene::solve_scene::<Exact>(&scene).unwrap();
        let Some(sh) = &s.shading else { continue };
        for (l, light) in sh.lights.iter().enumerate() {
            lights += 1;
            let p = sh.point.to_array();
            let light_at = &scene.lights[l].position;
            let direction = [0, 1, 2].map(|i| light_at[i].clone() - &p[i]);
            let blocked = (0..scene.objects.len()).any(|k| {
                let problem = Problem {
                    object: scene.objects[k].clone(),
                    ray: Ray {
                        origin: p.clone(),
                        direction: direction.clone(),
                    },
                    ..Problem::situation_a()
                };
                raysteps::solve::solve::<Exact>(&problem)
                    .unwrap()
                    .hits
                    .iter()
                    .any(|h| h.t > Exact::from(0) && h.t < Exact::from(1))
            });
            assert_eq!(light.shadowed, blocked, "light {l}:\n{toml}");
            culls += light.culled.len();
        }
    }
    assert!(lights >= 20 && culls >= 5, "{lights} lights, {culls} culls");
}

#[test]
fn models_placing_models_are_counted_before_they_are_expanded() {
    // Models each placing the next ten times: 10⁹ objects for nine of them, refused by
    // their nesting (one level a model: its instance, which holds the model's objects);
    // 10³ for three, refused at the 33rd object, at once, naming the limit and what to do.
    let (levels, expected) = (9, "more than 8 levels deep");
    let mut toml = String::from("[[models]]\nname = \"m0\"\nshape = \"sphere\"\n");
    for k in 1..=levels {
        toml.push_str(&format!("[[models]]\nname = \"m{k}\"\nshape = \"group\"\n"));
        for j in 0..10 {
            toml.push_str(&format!(
                "  [[models.children]]\n  model = \"m{}\"\n  translate = [{j}, 0, 0]\n",
                k - 1
            ));
        }
    }
    toml.push_str(&format!(
        "[[objects]]\nmodel = \"m{levels}\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n"
    ));
    let e = raysteps::problem::Input::from_toml(&toml, "chain.toml")
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(e.contains(expected), "{e}");
    let mut toml = String::from("[[models]]\nname = \"m0\"\nshape = \"sphere\"\n");
    for k in 1..=3 {
        toml.push_str(&format!("[[models]]\nname = \"m{k}\"\nshape = \"group\"\n"));
        for j in 0..10 {
            toml.push_str(&format!(
                "  [[models.children]]\n  model = \"m{}\"\n  translate = [{j}, 0, 0]\n",
                k - 1
            ));
        }
    }
    toml.push_str(
        "[[objects]]\nmodel = \"m3\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
    );
    let started = std::time::Instant::now();
    let e = raysteps::problem::Input::from_toml(&toml, "many.toml")
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(
        started.elapsed() < std::time::Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    assert!(e.contains("place more than 32 objects"), "{e}");
    assert!(e.contains("place fewer instances"), "{e}");
    // A chain of twelve models, each one level: nested 12 deep across models, past 8.
    let mut toml = String::from("[[models]]\nname = \"c0\"\nshape = \"sphere\"\n");
    for k in 1..=12 {
        toml.push_str(&format!(
            "[[models]]\nname = \"c{k}\"\nshape = \"group\"\n  [[models.children]]\n  model = \"c{}\"\n",
            k - 1
        ));
    }
    toml.push_str(
        "[[objects]]\nmodel = \"c12\"\n[ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n",
    );
    let e = raysteps::problem::Input::from_toml(&toml, "deep.toml")
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("more than 8 levels deep") && e.contains("counting the levels of the models"),
        "{e}"
    );
    assert!(e.starts_with("deep.toml:"), "{e}");
}
