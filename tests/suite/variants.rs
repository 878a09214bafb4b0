//! Seeded variants: the generator is SplitMix64 (checked against its published first
//! output and an independent Python implementation), one seed gives one set, every variant
//! meets the template's constraints when solved again, and the Moodle quiz carries each
//! variant's exact answers.

use crate::common;

use std::process::Command;

use raysteps::class::moodle::moodle_xml;
use raysteps::class::variants::generate;
use raysteps::exact::Exact;
use raysteps::rng::SplitMix64;
use raysteps::solve::solve;

const TEMPLATE: &str = include_str!("../../examples/variants-template.toml");

#[test]
fn splitmix64_matches_its_reference() {
    // 0xE220A8397B1DCDAF is SplitMix64's first output from seed 0 in Vigna's reference code.
    let mut rng = SplitMix64::new(0);
    assert_eq!(rng.next_u64(), 0xE220_A839_7B1D_CDAF);
    assert_eq!(rng.next_u64(), 7960286522194355700);
    // Seed 2026, by an independent Python implementation during development.
    let mut rng = SplitMix64::new(2026);
    assert_eq!(
        [rng.next_u64(), rng.next_u64(), rng.next_u64()],
        [
            15824617304438902051,
            8699989649721214301,
            12310341597754734734
        ]
    );
}

#[test]
fn one_seed_one_set() {
    let a = generate(TEMPLATE, "t.toml", 12, 2026).unwrap();
    let b = generate(TEMPLATE, "t.toml", 12, 2026).unwrap();
    let c = generate(TEMPLATE, "t.toml", 12, 2027).unwrap();
    let texts = |v: &[raysteps::class::variants::Variant]| {
        v.iter().map(|x| x.toml.clone()).collect::<Vec<_>>()
    };
    assert_eq!(texts(&a), texts(&b));
    assert_ne!(texts(&a), texts(&c));
}

#[test]
fn every_variant_meets_the_constraints() {
    let variants = generate(TEMPLATE, "t.toml", 20, 7).unwrap();
    let mut seen = std::collections::BTreeSet::new();
    for v in &variants {
        assert!(seen.insert(v.toml.clone()), "two variants alike");
        // The template asks for a hit with a t short to write exactly.
        let s = solve::<Exact>(v.problem().unwrap()).unwrap();
        let first = &s.hits[s.first_hit.expect("a hit")];
        assert!(first.t.to_plain().chars().count() <= 24, "{}", first.t);
        // Every drawn number is one the template allows.
        let scale_x = v.toml.lines().find(|l| l.starts_with("scale")).unwrap();
        assert!(
            ["scale = [1,", "scale = [2,", "scale = [3,"]
                .iter()
                .any(|p| scale_x.starts_with(p)),
            "{scale_x}"
        );
    }
    // Rational t with these numbers is mostly a tangent's: asked for.
    let rational = "[variants]\nhit = true\ntangent = true\nt = \"rational\"\n[object]\nshape = \"sphere\"\nscale = { pick = [1, 2] }\n\
                    [ray]\norigin = [{ range = [-4, 4] }, { range = [-4, 4] }, 5]\ndirection = [0, 0, -1]\n";
    for v in generate(rational, "r.toml", 5, 3).unwrap() {
        let s = solve::<Exact>(v.problem().unwrap()).unwrap();
        assert!(s.hits[s.first_hit.unwrap()].t.is_rational());
    }
}

/// `hit = true` asks for proper crossings, unless the template says `tangent = true`
/// (#29: a class drew a tangent variant and the key did not flag it). The unit sphere and
/// a ray along −z from (x, y, 5), x and y in {−1, 0, 1}: by hand it crosses when
/// x² + y² < 1 (only (0, 0)), is tangent when x² + y² = 1 (four origins), misses otherwise.
#[test]
fn a_hit_is_a_crossing_unless_tangents_are_asked_for() {
    let template = |tangent: &str| {
        format!(
            "[variants]\nhit = true\n{tangent}[object]\nshape = \"sphere\"\n\
             [ray]\norigin = [{{ range = [-1, 1] }}, {{ range = [-1, 1] }}, 5]\ndirection = [0, 0, -1]\n"
        )
    };
    let origin = |v: &raysteps::class::variants::Variant| {
        let p = v.problem().unwrap();
        let x = |k: usize| p.ray.origin[k].to_f64();
        x(0) * x(0) + x(1) * x(1)
    };
    let crossing = generate(&template(""), "c.toml", 1, 1).unwrap();
    assert_eq!(origin(&crossing[0]), 0.0);
    assert!(generate(&template(""), "c.toml", 2, 1).is_err());
    let all = generate(&template("tangent = true\n"), "t.toml", 5, 1).unwrap();
    let tangent = all.iter().filter(|v| origin(v) == 1.0).count();
    assert_eq!(tangent, 4);
}

#[test]
fn impossible_constraints_and_bad_placeholders_are_refused() {
    let few = "[object]\nshape = \"sphere\"\nscale = { pick = [1, 2] }\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n";
    assert!(
        generate(few, "f.toml", 3, 1)
            .unwrap_err()
            .to_string()
            .contains("only 2 distinct variants")
    );
    // Each bad placeholder is named at its line and column, where its `{` is.
    let bad = "[object]\nshape = \"sphere\"\nscale = { range = [3, 1] }\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n";
    let e = generate(bad, "b.toml", 1, 1).unwrap_err().to_string();
    assert!(e.starts_with("b.toml:3:9: ") && e.contains("empty"), "{e}");
    let bad = "[object]\nshape = \"sphere\"\n[[object.transform]]\nrotate_y = 30\n\
        [[object.transform]]\ntranslate = [1, { pick = [] }, 0]\n\
        [ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n";
    let e = generate(bad, "b.toml", 1, 1).unwrap_err().to_string();
    assert!(
        e.starts_with("b.toml:6:17: ") && e.contains("`pick`"),
        "{e}"
    );
    let bad = "[object]\nshape = \"sphere\"\nscale = { range = [1, 2], step = 0 }\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n";
    let e = generate(bad, "b.toml", 1, 1).unwrap_err().to_string();
    assert!(
        e.starts_with("b.toml:3:9: ") && e.contains("positive"),
        "{e}"
    );
}

#[test]
fn the_moodle_quiz_holds_each_answer() {
    let variants = generate(TEMPLATE, "t.toml", 4, 2026).unwrap();
    let options = raysteps::document::Options::new(raysteps::document::Format::Html);
    let judging = raysteps::class::check::Judging::default();
    let xml = moodle_xml(&variants, "Sphère <transformée>", judging, &options).unwrap();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>"));
    assert_eq!(xml.matches("<question type=\"cloze\">").count(), 4);
    assert!(xml.contains("Sphère &lt;transformée&gt;"));
    for v in &variants {
        let a = v.answers.as_ref().unwrap();
        assert!(
            xml.contains(&format!("{{1:NUMERICAL:={}:", a.t.1)),
            "t of variant {}",
            v.number
        );
    }
}

#[test]
fn the_command_writes_files_sheet_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let template = format!(
        "{}/examples/variants-template.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let run = |args: &[&str]| {
        crate::common::raysteps_command()
            .args(args)
            .output()
            .unwrap()
    };
    let d = dir.path().to_str().unwrap();
    let o = run(&[
        "variants", &template, "--count", "5", "--seed", "2026", "-o", d, "--lang", "en",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["variant-01.toml", "variant-05.toml", "sheet.md", "key.md"] {
        assert!(dir.path().join(f).is_file(), "{f}");
    }
    let key = std::fs::read_to_string(dir.path().join("key.md")).unwrap();
    assert!(
        key.starts_with("# Answer key")
            && key.matches("## Worked solution — Exercise").count() == 5,
        "{key}"
    );
    // The key's second table gives each variant's A, B, C and Δ (#29), as its own JSON
    // correction has them; the table's t is a root of that quadratic.
    for n in 1..=5 {
        let file = dir.path().join(format!("variant-{n:02}.toml"));
        let o = run(&["solve", file.to_str().unwrap(), "--format", "json"]);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let q = &v["quadratic"];
        let row = format!(
            "| {n} | ${}$ | ${}$ | ${}$ | ${}$ |",
            q["a"]["latex"].as_str().unwrap(),
            q["b"]["latex"].as_str().unwrap(),
            q["c"]["latex"].as_str().unwrap(),
            q["discriminant"]["latex"].as_str().unwrap()
        );
        assert!(key.contains(&row), "{row} in {key}");
        let f = |k: &str| q[k]["value"].as_f64().unwrap();
        if let Some(i) = v["first_hit"].as_u64() {
            let t = v["hits"][i as usize]["t"]["value"].as_f64().unwrap();
            let residual = f("a") * t * t + f("b") * t + f("c");
            assert!(
                residual.abs() < 1e-9 * (f("c").abs() + 1.0),
                "variant {n}: {residual}"
            );
        }
    }
    // Each correction shows its figure, written beside the key: the very figure `solve -o`
    // writes for that variant's file.
    for n in 1..=5 {
        let name = format!("figure-{n:02}.png");
        assert!(key.contains(&format!("]({name})")), "{name} in {key}");
        let png = std::fs::read(dir.path().join(&name)).unwrap();
        let alone = tempfile::tempdir().unwrap();
        let variant = dir.path().join(format!("variant-{n:02}.toml"));
        let o = run(&[
            "solve",
            variant.to_str().unwrap(),
            "--lang",
            "en",
            "-o",
            alone.path().to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let own = std::fs::read(alone.path().join(format!("variant-{n:02}.png"))).unwrap();
        assert!(png == own, "{name} differs from the variant's own figure");
    }
    // An HTML key holds its figures inside the page (a page shows no image from a file).
    let page = tempfile::tempdir().unwrap();
    let o = run(&[
        "variants",
        &template,
        "--count",
        "2",
        "--seed",
        "2026",
        "-o",
        page.path().to_str().unwrap(),
        "--format",
        "html",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let key = std::fs::read_to_string(page.path().join("key.html")).unwrap();
    assert_eq!(key.matches("<img src=\"data:image/png;base64,").count(), 2);
    assert!(!page.path().join("figure-01.png").exists());
    // --no-figure leaves them out.
    let bare = tempfile::tempdir().unwrap();
    let b = bare.path().to_str().unwrap();
    let o = run(&[
        "variants",
        &template,
        "--count",
        "2",
        "--seed",
        "2026",
        "-o",
        b,
        "--no-figure",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!bare.path().join("figure-01.png").exists());
    let key = std::fs::read_to_string(bare.path().join("key.md")).unwrap();
    assert!(!key.contains("figure-01.png"), "{key}");
    // A variant's file is a problem raysteps solves.
    let v1 = dir.path().join("variant-01.toml");
    assert!(
        run(&["solve", v1.to_str().unwrap(), "--format", "json"])
            .status
            .success()
    );
    let o = run(&[
        "variants", &template, "--count", "5", "--seed", "2026", "-o", d, "--format", "moodle",
        "--force",
    ]);
    assert!(o.status.success());
    assert!(
        std::fs::read_to_string(dir.path().join("quiz.xml"))
            .unwrap()
            .contains("NUMERICAL")
    );
}

#[test]
fn a_fixed_seed_gives_the_stored_set() {
    // Without constraints the first variant is the first draw. Placeholders are drawn in
    // key order (object.scale, then ray.origin's x and y), each from one SplitMix64 output
    // of seed 2026 (listed above): 15824617304438902051 mod 3 = 1 → scale 2;
    // 8699989649721214301 mod 9 = 8 → x = 4; 12310341597754734734 mod 9 = 8 → y = 4.
    let template = "[object]\nshape = \"sphere\"\nscale = { pick = [1, 2, 3] }\n\
                    [ray]\norigin = [{ range = [-4, 4] }, { range = [-4, 4] }, 5]\ndirection = [0, 0, -1]\n";
    let first = &generate(template, "s.toml", 1, 2026).unwrap()[0];
    let p = first.problem().unwrap();
    assert_eq!(
        p.ray.origin,
        [Exact::from(4), Exact::from(4), Exact::from(5)]
    );
    assert!(first.toml.contains("scale = 2"), "{}", first.toml);
}

#[test]
fn the_latex_sheet_and_key_compile() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let template = format!(
        "{}/examples/variants-template.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let d = dir.path().to_str().unwrap();
    let o = crate::common::raysteps_command()
        .args([
            "variants", &template, "--count", "3", "--seed", "5", "-o", d, "--format", "tex",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["sheet.tex", "key.tex"] {
        let out = Command::new("pdflatex")
            .args([
                "-interaction=nonstopmode",
                "-halt-on-error",
                "-no-shell-escape",
                f,
            ])
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{f}: {}",
            String::from_utf8_lossy(&out.stdout)
                .lines()
                .filter(|l| l.starts_with('!'))
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}

/// Two spheres on the z axis, seen from the origin along z: each is met first at its
/// centre's z minus its radius, so the visible one is the smaller of the two (worked by
/// hand, not by the solver).
const SCENE_TEMPLATE: &str = "title = \"Deux sphères\"\n\
    [[objects]]\nname = \"grande\"\nshape = \"sphere\"\nscale = { pick = [2, 3] }\ntranslate = [0, 0, { range = [6, 9] }]\n\
    [[objects]]\nname = \"petite\"\nshape = \"sphere\"\ntranslate = [0, 0, { range = [3, 8] }]\n\
    [ray]\norigin = [0, 0, 0]\ndirection = [0, 0, 1]\n";

#[test]
fn scene_variants_answer_with_the_visible_hit() {
    let variants = generate(SCENE_TEMPLATE, "scene.toml", 6, 11).unwrap();
    for v in &variants {
        let value: toml::Table = toml::from_str(&v.toml).unwrap();
        let objects = value["objects"].as_array().unwrap();
        let near = |o: &toml::Value| {
            let z = o["translate"][2].as_integer().unwrap();
            let r = o.get("scale").map_or(1, |s| s.as_integer().unwrap());
            z - r
        };
        let (big, small) = (near(&objects[0]), near(&objects[1]));
        let a = v.answers.as_ref().unwrap();
        let t = big.min(small);
        assert_eq!(a.t.0, t.to_string(), "{}", v.toml);
        // The first object wins a tie: the scene's order.
        assert_eq!(
            a.object,
            Some(if big <= small { 1 } else { 2 }),
            "{}",
            v.toml
        );
        assert_eq!(a.point_world[2].0, t.to_string());
        assert_eq!(a.normal_world[2].0, "-1");
    }
}

#[test]
fn scene_variants_write_every_format() {
    let dir = tempfile::tempdir().unwrap();
    let template = dir.path().join("scene.toml");
    std::fs::write(&template, SCENE_TEMPLATE).unwrap();
    for format in ["md", "tex", "html", "moodle", "exercise"] {
        let out = dir.path().join(format);
        let status = crate::common::raysteps_command()
            .args([
                "variants",
                template.to_str().unwrap(),
                "--count",
                "3",
                "--seed",
                "4",
            ])
            .args(["--format", format, "-o", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(
            status.status.success(),
            "{format}: {}",
            String::from_utf8_lossy(&status.stderr)
        );
    }
    let quiz = std::fs::read_to_string(dir.path().join("moodle/quiz.xml")).unwrap();
    // The object seen is asked as a choice among the objects and "no object".
    assert!(quiz.contains("MULTICHOICE:"), "{quiz}");
    assert!(
        quiz.contains("Objet 1 (grande)") && quiz.contains("aucun objet"),
        "{quiz}"
    );
    let key = std::fs::read_to_string(dir.path().join("md/key.md")).unwrap();
    assert!(
        key.contains("### Le point visible"),
        "one level down in the key"
    );
    let sheet = std::fs::read_to_string(dir.path().join("md/sheet.md")).unwrap();
    assert!(sheet.contains("La scène compte 2 objets"));
    assert!(
        !sheet.contains("Le point visible"),
        "the sheet asks, it does not answer"
    );
    if common::tool("pdflatex") {
        for file in ["sheet.tex", "key.tex"] {
            let out = std::process::Command::new("pdflatex")
                .args([
                    "-interaction=nonstopmode",
                    "-halt-on-error",
                    "-no-shell-escape",
                    file,
                ])
                .current_dir(dir.path().join("tex"))
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{file}: {}",
                String::from_utf8_lossy(&out.stdout)
            );
        }
    }
}

/// The class is worked on every core, and its files are the same bytes on one thread as on
/// three: each variant's correction and figure depend on that variant alone and are put
/// together in the variants' order.
#[test]
fn the_class_is_the_same_bytes_on_one_thread_and_on_three() {
    let template = format!(
        "{}/examples/variants-template.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let class = |threads: &str| {
        let dir = tempfile::tempdir().unwrap();
        let o = crate::common::raysteps_command()
            .args([
                "variants",
                &template,
                "--count",
                "6",
                "--seed",
                "11",
                "-o",
                dir.path().to_str().unwrap(),
                "--format",
                "tex",
            ])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                let name = e.file_name().to_string_lossy().into_owned();
                (name, std::fs::read(e.path()).unwrap())
            })
            .collect();
        files.sort();
        files
    };
    let one = class("1");
    let three = class("3");
    let names: Vec<&str> = one.iter().map(|(n, _)| n.as_str()).collect();
    // 6 problem files, the sheet, the key, 6 figures and the manifest.
    assert_eq!(names.len(), 15, "{names:?}");
    assert!(names.contains(&"figure-06.png") && names.contains(&"key.tex"));
    let key =
        String::from_utf8_lossy(&one.iter().find(|(n, _)| n == "key.tex").unwrap().1).into_owned();
    assert_eq!(key.matches("\\includegraphics").count(), 6, "{key}");
    assert_eq!(
        names,
        three.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>()
    );
    for ((name, a), (_, b)) in one.iter().zip(&three) {
        assert!(a == b, "{name} differs between one thread and three");
    }
}

#[test]
fn a_template_may_move_a_group_and_an_instance() {
    // One unit sphere in a group moved along y by a range, and a model (a unit cube)
    // placed by an instance moved along x by a pick; the ray along z at x = 0, y = 0 meets
    // the sphere when the group's y is 0 (t = 4 from z = −5) and the cube, placed at
    // x = 0, at its face z = −1 (t = 4 as well) — the sphere, first in the scene's order,
    // wins the tie. With the group at y = 3 the sphere is missed.
    let template = "[[models]]\nname = \"bloc\"\nshape = \"group\"\n\
        [[models.children]]\nshape = \"cube\"\n\
        [[objects]]\nname = \"g\"\nshape = \"group\"\ntranslate = [0, { pick = [0, 3] }, 0]\n\
        [[objects.children]]\nshape = \"sphere\"\n\
        [[objects]]\nname = \"i\"\nmodel = \"bloc\"\ntranslate = [{ pick = [0, 5] }, 0, 0]\n\
        [ray]\norigin = [0, 0, -5]\ndirection = [0, 0, 1]\n";
    let variants = generate(template, "groups.toml", 4, 3).unwrap();
    assert_eq!(variants.len(), 4);
    let mut seen = std::collections::BTreeSet::new();
    for v in &variants {
        let raysteps::problem::Input::Scene(scene) = &v.input else {
            panic!("a scene: {}", v.toml)
        };
        // The group g, and the instance i (one group holding the model's cube).
        assert_eq!(scene.groups.len(), 2, "{}", v.toml);
        let value: toml::Table = toml::from_str(&v.toml).unwrap();
        let objects = value["objects"].as_array().unwrap();
        let y = objects[0]["translate"][1].as_integer().unwrap();
        let x = objects[1]["translate"][0].as_integer().unwrap();
        seen.insert((x, y));
        let expected = match (y, x) {
            (0, _) => Some(1),
            (_, 0) => Some(2),
            _ => None,
        };
        match &v.answers {
            Some(a) => {
                assert_eq!(a.object, expected, "{}", v.toml);
                assert_eq!(a.t.0, "4", "{}", v.toml);
            }
            None => assert_eq!(expected, None, "{}", v.toml),
        }
    }
    assert_eq!(seen.len(), 4, "the four placements, each once");
}

/// A template whose statement names its picked numbers by fields.
const NAMED: &str = "title = { fr = \"Sphère tournée de {{ rotate_z }}°\", en = \"A sphere turned by {{ rotate_z }}°\" }\n\
statement = { fr = \"La sphère unité, tournée de θz = {{ rotate_z }}° puis centrée en ({{ translate_x }} ; {{ k }} ; 0), est visée depuis r₀ = ({{ origin_x }} ; 4 ; 0).\", en = \"The unit sphere, turned by θz = {{ rotate_z }}° and centred at ({{ translate_x }}, {{ k }}, 0), is aimed at from r₀ = ({{ origin_x }}, 4, 0).\" }\n\
[object]\nshape = \"sphere\"\n\
rotate = [0, 0, { pick = [0, 30, 60, 90] }]\n\
translate = [{ range = [-3, 3] }, { pick = [\"1/2\", 1], name = \"k\" }, 0]\n\
[ray]\norigin = [{ range = [5, 7] }, 4, 0]\ndirection = [-1, -1, 0]\n";

#[test]
fn every_variant_states_its_own_numbers() {
    let variants = generate(NAMED, "named.toml", 30, 7).unwrap();
    let mut angles = std::collections::BTreeSet::new();
    for v in &variants {
        // The variant's own numbers, read back from its problem file.
        let file: toml::Table = toml::from_str(&v.toml).unwrap();
        let object = file["object"].as_table().unwrap();
        let angle = object["rotate"][2].as_integer().unwrap();
        let x = object["translate"][0].as_integer().unwrap();
        let k = match &object["translate"][1] {
            toml::Value::String(s) if s == "1/2" => "1/2".to_owned(),
            other => other.as_integer().unwrap().to_string(),
        };
        let origin = file["ray"]["origin"][0].as_integer().unwrap();
        angles.insert(angle);
        let statement = file["statement"]["fr"].as_str().unwrap();
        assert_eq!(
            statement,
            format!(
                "La sphère unité, tournée de θz = {angle}° puis centrée en ({x} ; {k} ; 0), est visée depuis r₀ = ({origin} ; 4 ; 0)."
            )
        );
        assert_eq!(
            file["title"]["en"].as_str().unwrap(),
            format!("A sphere turned by {angle}°")
        );
        assert!(!v.toml.contains("{{"), "{}", v.toml);
        // What the documents read is the problem's own text.
        assert_eq!(
            v.title(raysteps::problem::Lang::Fr).unwrap(),
            format!("Sphère tournée de {angle}°")
        );
    }
    assert!(angles.len() > 1, "the picks change the angle: {angles:?}");
}

#[test]
fn the_key_and_pages_of_a_class_carry_each_variants_statement() {
    let dir = tempfile::tempdir().unwrap();
    let template = dir.path().join("named.toml");
    std::fs::write(&template, NAMED).unwrap();
    let out = dir.path().join("class");
    for format in ["md", "exercise"] {
        let o = common::raysteps_command()
            .args([
                "variants",
                template.to_str().unwrap(),
                "--count",
                "6",
                "--seed",
                "3",
            ])
            .args(["--no-figure", "--force", "--format", format, "-o"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let key = std::fs::read_to_string(out.join("key.md")).unwrap();
    for n in 1..=6 {
        let toml: toml::Table = toml::from_str(
            &std::fs::read_to_string(out.join(format!("variant-{n:02}.toml"))).unwrap(),
        )
        .unwrap();
        let statement = toml["statement"]["fr"].as_str().unwrap();
        let angle = toml["object"]["rotate"][2].as_integer().unwrap();
        assert!(statement.contains(&format!("θz = {angle}°")), "{statement}");
        assert!(
            key.contains(statement),
            "variant {n}'s statement is not in the key"
        );
        let page = std::fs::read_to_string(out.join(format!("exercise-{n:02}.html"))).unwrap();
        assert!(
            page.contains(&format!("θz = {angle}°")),
            "variant {n}'s page"
        );
    }
}

#[test]
fn a_statement_that_writes_a_picked_number_is_refused_at_its_place() {
    let stale = "statement = \"La sphère tournée de θz = 45°.\"\n[object]\nshape = \"sphere\"\n\
                 rotate = [0, 0, { pick = [0, 30, 45, 60] }]\n[ray]\norigin = [5, 0, 0]\ndirection = [-1, 0, 0]\n";
    let e = generate(stale, "stale.toml", 3, 1).unwrap_err().to_string();
    assert!(e.starts_with("stale.toml:1:40: "), "{e}");
    assert!(e.contains("45") && e.contains("{{ rotate_z }}"), "{e}");
    // A number no pick takes is the template's own, and stays.
    let fine = stale.replace("θz = 45°", "un rayon de 5 cm");
    generate(&fine, "fine.toml", 3, 1).unwrap();
    // A field naming nothing picked.
    let unknown = "statement = \"θz = {{ rotate_y }}°\"\n[object]\nshape = \"sphere\"\n\
                   rotate = [0, 0, { pick = [0, 30] }]\n[ray]\norigin = [5, 0, 0]\ndirection = [-1, 0, 0]\n";
    let e = generate(unknown, "unknown.toml", 2, 1)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("unknown.toml:1:19: "), "{e}");
    assert!(e.contains("rotate_z"), "the picked names are listed: {e}");
}

#[test]
fn a_mesh_templates_class_holds_its_model_and_every_variant_solves() {
    let dir = tempfile::tempdir().unwrap();
    let examples = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    std::fs::copy(examples.join("pyramid.obj"), dir.path().join("pyramid.obj")).unwrap();
    let template = dir.path().join("mesh-template.toml");
    std::fs::write(
        &template,
        "[object]\nshape = \"mesh\"\nfile = \"pyramid.obj\"\n\
         translate = [{ range = [-1, 1] }, 0, 0]\n\
         [ray]\norigin = [0, 0.25, -5]\ndirection = [0, 0, 1]\n",
    )
    .unwrap();
    let out = dir.path().join("class");
    let o = common::raysteps_command()
        .args([
            "variants",
            template.to_str().unwrap(),
            "--count",
            "3",
            "--seed",
            "1",
        ])
        .args(["--no-figure", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read(out.join("pyramid.obj")).unwrap(),
        std::fs::read(examples.join("pyramid.obj")).unwrap()
    );
    for n in 1..=3 {
        let variant = out.join(format!("variant-{n:02}.toml"));
        let o = common::raysteps_command()
            .args(["solve", "--format", "json"])
            .arg(&variant)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "variant {n}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}
