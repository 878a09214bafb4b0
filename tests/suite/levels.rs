//! Models taught level by level (#40 item 2): a grouped object's matrices under each
//! level's name, M(object→world) as the product of the levels' (M_bras · M_main ·
//! M_doigt), the normal carried back level by level, each instance once, and the boxes in
//! words. The expected values are worked by hand (the arm), or computed here from the
//! problem's own numbers with this file's f64 matrices (random trees).

use raysteps::problem::Input;

fn render(toml: &str, format: raysteps::document::Format) -> String {
    let input = Input::from_toml(toml, "levels.toml").unwrap();
    let options = raysteps::document::Options {
        lang: Some(raysteps::problem::Lang::En),
        figure: false,
        ..raysteps::document::Options::new(format)
    };
    raysteps::document::render_input_text(&input, &options).unwrap()
}

fn say(key: &str) -> String {
    crate::common::lit::say(key)
}

fn example(name: &str) -> &'static str {
    raysteps::problem::EXAMPLES
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap()
        .1
}

#[test]
fn the_arm_is_worked_level_by_level_with_each_matrix_under_its_name() {
    let md = render(example("arm"), raysteps::document::Format::Markdown);
    let finger = md
        .split("## Object 1 — doigt")
        .nth(1)
        .and_then(|s| s.split("## Object 2").next())
        .unwrap();
    // The three levels of the finger, innermost first, each under its name.
    for (key, number, name) in [
        ("level_object", "1", "doigt"),
        ("level_group", "2", "main"),
        ("level_group", "3", "bras"),
    ] {
        let heading = say(key).replace("NUMBER", number).replace("NAME", name);
        assert_eq!(
            finger.matches(&format!("**{heading}**")).count(),
            1,
            "{heading}\n{finger}"
        );
    }
    // By hand: M(doigt) = Tr(1/2, 0, 0)·Sc(1/2, 1/4, 1/4); M(main) = Tr(2, 0, 0);
    // M(bras) = Tr(0, 1, 0)·Rz(90°), which sends (x, y) to (−y, x + 1).
    let pm = |rows: [&str; 3]| {
        format!(
            "\\begin{{pmatrix}} {} \\\\ {} \\\\ {} \\\\ 0 & 0 & 0 & 1 \\end{{pmatrix}}",
            rows[0], rows[1], rows[2]
        )
    };
    let doigt = pm([
        "\\frac{1}{2} & 0 & 0 & \\frac{1}{2}",
        "0 & \\frac{1}{4} & 0 & 0",
        "0 & 0 & \\frac{1}{4} & 0",
    ]);
    let bras = pm(["0 & -1 & 0 & 0", "1 & 0 & 0 & 1", "0 & 0 & 1 & 0"]);
    assert!(
        finger.contains(&format!(
            "M_{{\\text{{doigt}}}} = \\mathrm{{Tr}} \\cdot \\mathrm{{Sc}} = {doigt}"
        )),
        "{finger}"
    );
    assert!(
        finger.contains(&format!(
            "M_{{\\text{{bras}}}} = \\mathrm{{Tr}} \\cdot R_z = {bras}"
        )),
        "{finger}"
    );
    // M(main)·M(doigt) = Tr(5/2, 0, 0)·Sc(1/2, 1/4, 1/4); then M(bras) on the left:
    // x' = −y/4, y' = x/2 + 7/2, z' = z/4.
    let partial = pm([
        "\\frac{1}{2} & 0 & 0 & \\frac{5}{2}",
        "0 & \\frac{1}{4} & 0 & 0",
        "0 & 0 & \\frac{1}{4} & 0",
    ]);
    assert!(
        finger.contains(&format!(
            "M_{{\\text{{main}}}} \\cdot M_{{\\text{{doigt}}}} = {partial}"
        )),
        "{finger}"
    );
    let whole = pm([
        "0 & -\\frac{1}{4} & 0 & 0",
        "\\frac{1}{2} & 0 & 0 & \\frac{7}{2}",
        "0 & 0 & \\frac{1}{4} & 0",
    ]);
    assert!(
        finger.contains(&format!(
            "M_{{o \\to m}} = M_{{\\text{{bras}}}} \\cdot M_{{\\text{{main}}}} \\cdot M_{{\\text{{doigt}}}} = {whole}"
        )),
        "{finger}"
    );
    // Its inverse by hand: x = 2y' − 7, y = −4x', z = 4z'.
    let inverse = pm(["0 & 2 & 0 & -7", "-4 & 0 & 0 & 0", "0 & 0 & 4 & 0"]);
    assert!(
        finger.contains(&format!(
            "M_{{m \\to o}} = M_{{\\text{{doigt}}}}^{{-1}} \\cdot M_{{\\text{{main}}}}^{{-1}} \\cdot M_{{\\text{{bras}}}}^{{-1}} = {inverse}"
        )),
        "{finger}"
    );
    // The ray from (0, 6, 0) down y enters the finger's top (y = 4, t = 2), the face +x of
    // the cube: n_o = (1, 0, 0). Level by level: Sc's inverse transpose doubles x, the
    // translation keeps it, Rz(90°) turns it to y.
    for (n, from, symbol, v) in [
        ("1", "\\vec n_o", "doigt", "2,\\; 0,\\; 0"),
        ("2", "\\vec n_{(1)}", "main", "2,\\; 0,\\; 0"),
        ("3", "\\vec n_{(2)}", "bras", "0,\\; 2,\\; 0"),
    ] {
        let line = format!(
            "\\vec n_{{({n})}} = (M_{{\\text{{{symbol}}}}}^{{-1}})^{{T}}\\, {from} = \\left({v}\\right)"
        );
        assert!(finger.contains(&line), "{line}\n{finger}");
    }
    assert!(finger.contains(&say("levels_normal_equal")), "{finger}");
    // The boxes in words: the arm's two boxes met, the lamp's missed, which spares the
    // bulb's test, one of the three objects.
    assert!(
        md.contains(&say("boxes_met").replace("NAMES", "bras and main")),
        "{md}"
    );
    let spared = say("boxes_spared_one").replace("TOTAL", "3");
    assert!(
        md.contains(
            &say("boxes_missed_one")
                .replace("NAMES", "lampe")
                .replace("SPARED", &spared)
        ),
        "{md}"
    );
    // In JSON, the finger's levels with their own matrices, for programs.
    let v: serde_json::Value =
        serde_json::from_str(&render(example("arm"), raysteps::document::Format::Json)).unwrap();
    let levels = v["objects"][0]["levels"].as_array().unwrap();
    let names: Vec<&str> = levels.iter().map(|l| l["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["doigt", "main", "bras"]);
    assert_eq!(levels[2]["matrix"][1][3]["exact"], "1");
    assert_eq!(levels[2]["matrix"][0][1]["exact"], "-1");
    assert_eq!(levels[0]["kind"], "object");
    assert_eq!(levels[1]["group"], 1);
}

#[test]
fn each_instance_is_one_level_named_by_its_place() {
    let md = render(example("group"), raysteps::document::Format::Markdown);
    let boxes = md.split("## Object 1").next().unwrap();
    for side in 1..=6 {
        let heading = format!(
            "**{}**",
            say("group_heading").replace("NAME", &format!("côté {side}"))
        );
        assert_eq!(boxes.matches(&heading).count(), 1, "{heading}\n{boxes}");
    }
    // The model is named once per instance, and never as a group of its own.
    let instance = say("group_instance").replace("MODEL", "côté");
    assert_eq!(boxes.matches(&instance).count(), 6, "{boxes}");
    let model_alone = format!("**{}**", say("group_heading").replace("NAME", "côté"));
    assert!(!boxes.contains(&model_alone), "{boxes}");
    // The instance's level: its placement applied after the model's. Side 2 turns by 60°.
    let side2 = md.split("## Object 3 — coin").nth(1).unwrap();
    let level = say("level_instance")
        .replace("NUMBER", "2")
        .replace("NAME", "côté 2")
        .replace("MODEL", "côté");
    assert!(side2.contains(&format!("**{level}**")), "{side2}");
    // Side 1 does not turn: its level moves nothing and is left out of the product.
    let side1 = md.split("## Object 1 — coin").nth(1).unwrap();
    let idle = say("level_identity").replace("SYMBOL", "M_{\\text{côté 1}}");
    assert!(side1.contains(&idle), "{side1}");
    assert!(side1.contains("M_{o \\to m} = M_{\\text{hexagone}} \\cdot M_{\\text{coin}} ="));
}

/// A 4×4 matrix of f64, for the random trees' independent products.
type M4 = [[f64; 4]; 4];

fn mul(a: &M4, b: &M4) -> M4 {
    std::array::from_fn(|r| std::array::from_fn(|c| (0..4).map(|k| a[r][k] * b[k][c]).sum()))
}

fn identity() -> M4 {
    std::array::from_fn(|r| std::array::from_fn(|c| if r == c { 1.0 } else { 0.0 }))
}

/// Tr · Rz · Ry · Rx · Sc, the slides' order, from the numbers a node gives.
fn placement(scale: [f64; 3], degrees: [f64; 3], translate: [f64; 3]) -> M4 {
    let mut s = identity();
    (0..3).for_each(|i| s[i][i] = scale[i]);
    let rot = |axis: usize, deg: f64| {
        let (sin, cos) = deg.to_radians().sin_cos();
        let (i, j) = [(1, 2), (2, 0), (0, 1)][axis];
        let mut m = identity();
        m[i][i] = cos;
        m[j][j] = cos;
        m[i][j] = -sin;
        m[j][i] = sin;
        m
    };
    let mut t = identity();
    (0..3).for_each(|i| t[i][3] = translate[i]);
    let r = mul(
        &rot(2, degrees[2]),
        &mul(&rot(1, degrees[1]), &rot(0, degrees[0])),
    );
    mul(&t, &mul(&r, &s))
}

/// A node's transformation, as TOML and as its matrix.
struct Placed {
    toml: String,
    matrix: M4,
}

struct Rng(u64);

impl Rng {
    fn below(&mut self, n: u64) -> u64 {
        // splitmix64
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) % n
    }

    fn pick<T: Copy>(&mut self, from: &[T]) -> T {
        from[self.below(from.len() as u64) as usize]
    }

    /// A placement, its angles picked from `angles` (the leaves' quarter turns keep the exact numbers
    /// small, the groups' any of the slides' angles).
    fn placed(&mut self, angles: &[f64]) -> Placed {
        let scales = [1.0, 0.5, 2.0, 0.25, 3.0];
        let moves = [0.0, 1.0, -1.0, 0.5, 2.0];
        let scale = [self.pick(&scales), self.pick(&scales), self.pick(&scales)];
        let degrees = [self.pick(angles), self.pick(angles), self.pick(angles)];
        let translate = [self.pick(&moves), self.pick(&moves), self.pick(&moves)];
        let list = |v: [f64; 3]| format!("[{}, {}, {}]", v[0], v[1], v[2]);
        Placed {
            toml: format!(
                "scale = {}\nrotate = {}\ntranslate = {}\n",
                list(scale),
                list(degrees),
                list(translate)
            ),
            matrix: placement(scale, degrees, translate),
        }
    }
}

fn close(a: &M4, json: &serde_json::Value) -> bool {
    (0..4).all(|r| (0..4).all(|c| (a[r][c] - json[r][c]["value"].as_f64().unwrap()).abs() < 1e-9))
}

#[test]
fn on_random_trees_the_levels_multiply_to_the_placement_and_the_sentences_hold() {
    let mut rng = Rng(20261225);
    let mut worked = 0;
    for case in 0..14 {
        // A chain of 1 to 3 groups, each holding a leaf and the next group; the outermost
        // is an instance of a model (its placement after the model's) one time in two.
        let depth = 1 + rng.below(3) as usize;
        let instance = rng.below(2) == 0;
        let mut toml = String::new();
        let mut models = String::new();
        let mut group_matrices: Vec<M4> = Vec::new();
        let mut leaf_matrices: Vec<M4> = Vec::new();
        let mut names: Vec<String> = Vec::new();
        for level in 0..depth {
            let header = if level == 0 {
                if instance {
                    "models".to_owned()
                } else {
                    "objects".to_owned()
                }
            } else {
                format!(
                    "{}{}",
                    if instance { "models" } else { "objects" },
                    ".children".repeat(level)
                )
            };
            let group = rng.placed(&[0.0, 30.0, 45.0, 90.0, -60.0, 135.0]);
            let name = format!("g{level}");
            let text = format!(
                "[[{header}]]\nname = \"{name}\"\nshape = \"group\"\n{}",
                group.toml
            );
            let leaf = rng.placed(&[0.0, 90.0, 180.0]);
            let shape = rng.pick(&["sphere", "cube"]);
            let leaf_text = format!(
                "[[{header}.children]]\nname = \"o{level}\"\nshape = \"{shape}\"\n{}",
                leaf.toml
            );
            if instance {
                models.push_str(&text);
                models.push_str(&leaf_text);
            } else {
                toml.push_str(&text);
                toml.push_str(&leaf_text);
            }
            group_matrices.push(group.matrix);
            leaf_matrices.push(leaf.matrix);
            names.push(name);
        }
        if instance {
            let placed = rng.placed(&[0.0, 30.0, 90.0]);
            toml = format!(
                "{models}[[objects]]\nname = \"inst\"\nmodel = \"g0\"\n{}",
                placed.toml
            );
            // The instance's level: its placement after the model's own.
            group_matrices[0] = mul(&placed.matrix, &group_matrices[0]);
            names[0] = "inst".to_owned();
        }
        // The ray aims at one leaf's centre (so that most cases carry a normal), offset a
        // little, from far along −z.
        let aim = rng.below(depth as u64) as usize;
        let mut centre = leaf_matrices[aim];
        for g in (0..=aim).rev() {
            centre = mul(&group_matrices[g], &centre);
        }
        // (To eighths: a short decimal keeps the exact numbers small.)
        let eighths = |x: f64| (x * 8.0).round() / 8.0;
        let offset = rng.pick(&[0.0, 0.125, -0.25]);
        toml.push_str(&format!(
            "[ray]\norigin = [{}, {}, {}]\ndirection = [0, 0, 1]\n",
            eighths(centre[0][3] + offset),
            eighths(centre[1][3]),
            eighths(centre[2][3] - 100.0)
        ));
        let v: serde_json::Value =
            serde_json::from_str(&render(&toml, raysteps::document::Format::Json)).unwrap();
        let objects = v["objects"].as_array().unwrap();
        assert_eq!(objects.len(), depth, "case {case}: {toml}");
        // The leaves come depth first: leaf j sits in groups 0..=j.
        for (j, object) in objects.iter().enumerate() {
            let levels = object["levels"].as_array().unwrap();
            assert_eq!(levels.len(), j + 2, "case {case}: {toml}");
            assert!(
                close(&leaf_matrices[j], &levels[0]["matrix"]),
                "case {case} leaf {j}: {toml}"
            );
            let mut whole = leaf_matrices[j];
            for g in (0..=j).rev() {
                let level = &levels[j + 1 - g];
                assert_eq!(level["name"], names[g], "case {case}: {toml}");
                assert!(
                    close(&group_matrices[g], &level["matrix"]),
                    "case {case} group {g}: {toml}"
                );
                whole = mul(&group_matrices[g], &whole);
            }
            assert!(
                close(&whole, &object["object_to_world"]),
                "case {case} leaf {j}: {toml}"
            );
        }
        // The Markdown: every object's section is level by level, and where the normal is
        // carried so, the sentence that says the two ways agree is the exact one (exact
        // arithmetic: the same product, grouped otherwise).
        let md = render(&toml, raysteps::document::Format::Markdown);
        let carried = md.matches(&say("levels_normal_book")).count();
        assert_eq!(
            md.matches(&say("levels_normal_equal")).count(),
            carried,
            "case {case}"
        );
        assert!(
            !md.contains("SPARED") && !md.contains("NAMES"),
            "case {case}"
        );
        // The boxes' count of spared tests is the objects under a missed box.
        let groups = v["groups"].as_array().unwrap();
        let culled = (0..depth)
            .filter(|&k| {
                groups.iter().any(|g| {
                    g["box_hit"] == false && g["objects"].as_array().unwrap().iter().any(|o| o == k)
                })
            })
            .count();
        let missed = groups.iter().any(|g| g["box_hit"] == false);
        if missed {
            let key = if culled == 1 {
                "boxes_spared_one"
            } else {
                "boxes_spared"
            };
            let spared = say(key)
                .replace("COUNT", &culled.to_string())
                .replace("TOTAL", &depth.to_string());
            assert!(md.contains(&spared), "case {case}: {spared}\n{md}");
        } else if groups
            .iter()
            .any(|g| g["box_hit"] == true && g["bounding_box"].is_object())
        {
            assert!(md.contains(&say("boxes_missed_none")), "case {case}");
        }
        worked += carried;
    }
    assert!(worked >= 8, "only {worked} normals carried level by level");
}
