//! The student's channels judged alike: the corpus of answers files in `tests/answers/`
//! (as students write them, in French and English, each with its verdicts worked out by
//! hand in its header) run through `raysteps check` and typed into the exercise page in
//! headless Chromium, with the same verdicts and mistakes from both; the page makes no
//! request but its own file.
//!
//! A corpus file's header: `# problem: NAME` (a built-in example, or `problems/FILE` under
//! tests/answers), `# lang: en` (optional), `# expect: STEP=VERDICT …` (every step it
//! gives), `# mistakes: STEP=KEY,KEY …` (the mistakes named, in order; none elsewhere).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

struct Case {
    name: String,
    problem: PathBuf,
    lang: Option<String>,
    text: String,
    expect: BTreeMap<String, String>,
    mistakes: BTreeMap<String, Vec<String>>,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn header<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    text.lines()
        .find_map(|l| l.strip_prefix(&format!("# {key}: ")))
}

fn pairs(line: &str) -> BTreeMap<String, String> {
    line.split_whitespace()
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap();
            (k.to_owned(), v.to_owned())
        })
        .collect()
}

fn corpus() -> Vec<Case> {
    let dir = root().join("tests/answers");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let problem = header(&text, "problem").unwrap();
            let problem = match problem.strip_prefix("problems/") {
                Some(file) => dir.join("problems").join(file),
                None => root().join("examples").join(format!("{problem}.toml")),
            };
            Case {
                name: path.file_stem().unwrap().to_string_lossy().into_owned(),
                problem,
                lang: header(&text, "lang").map(str::to_owned),
                expect: pairs(header(&text, "expect").unwrap()),
                mistakes: header(&text, "mistakes")
                    .map(pairs)
                    .unwrap_or_default()
                    .into_iter()
                    .map(|(k, v)| (k, v.split(',').map(str::to_owned).collect()))
                    .collect(),
                text,
            }
        })
        .collect()
}

fn raysteps(args: &[&str]) -> std::process::Output {
    crate::common::raysteps_command()
        .args(args)
        .output()
        .unwrap()
}

/// `raysteps check --format json`: each step's verdict and mistakes.
fn cli_verdicts(case: &Case, answers: &Path) -> BTreeMap<String, (String, Vec<String>)> {
    let mut args = vec![
        "check".to_owned(),
        case.problem.display().to_string(),
        answers.display().to_string(),
        "--format".to_owned(),
        "json".to_owned(),
    ];
    if let Some(lang) = &case.lang {
        args.extend(["--lang".to_owned(), lang.clone()]);
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = raysteps(&args);
    let code = out.status.code().unwrap();
    assert!(code == 0 || code == 1, "{}: exit {code}", case.name);
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    report["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let mistakes = s["diagnosis"]
                .as_array()
                .unwrap()
                .iter()
                .map(|m| m.as_str().unwrap().to_owned())
                .collect();
            // A scene object's or group's step is named as its page field: objects.N.step,
            // groups.N.step.
            let step = s["step"].as_str().unwrap();
            let name = match (s["object"].as_u64(), s["group"].as_u64()) {
                (Some(k), _) => format!("objects.{k}.{step}"),
                (_, Some(k)) => format!("groups.{k}.{step}"),
                _ => step.to_owned(),
            };
            (name, (s["verdict"].as_str().unwrap().to_owned(), mistakes))
        })
        .collect()
}

#[test]
fn check_gives_the_verdicts_worked_by_hand() {
    let cases = corpus();
    assert!(cases.len() >= 40, "{} answers files", cases.len());
    let en = cases
        .iter()
        .filter(|c| c.lang.as_deref() == Some("en"))
        .count();
    assert!(en >= 3 && cases.len() - en >= 30);
    for case in &cases {
        let path = root()
            .join("tests/answers")
            .join(format!("{}.toml", case.name));
        let got = cli_verdicts(case, &path);
        let verdicts: BTreeMap<String, String> = got
            .iter()
            .map(|(k, (v, _))| (k.clone(), v.clone()))
            .collect();
        assert_eq!(verdicts, case.expect, "{}", case.name);
        for (step, (_, mistakes)) in &got {
            let want = case.mistakes.get(step).cloned().unwrap_or_default();
            assert_eq!(mistakes, &want, "{}: {step}", case.name);
        }
    }
}

/// What a student types into the page's fields for an answers file: each value's text
/// as written (a decimal keeps its trailing zeros; a string loses its quotes).
fn typed(text: &str) -> BTreeMap<String, String> {
    // The literals of one array's text, split at the commas outside quotes.
    fn items(s: &str) -> Vec<String> {
        let mut out = vec![String::new()];
        let mut quoted = false;
        for c in s.chars() {
            match c {
                '"' => quoted = !quoted,
                ',' if !quoted => out.push(String::new()),
                '[' | ']' if !quoted => {}
                c => out.last_mut().unwrap().push(c),
            }
        }
        out.into_iter()
            .map(|x| x.trim().to_owned())
            .filter(|x| !x.is_empty())
            .collect()
    }
    let mut out = BTreeMap::new();
    // Under a table [objects.N], a key is the field objects.N.key.
    let mut table = String::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        if let Some(name) = line
            .trim()
            .strip_prefix('[')
            .and_then(|l| l.strip_suffix(']'))
        {
            table = format!("{name}.");
            continue;
        }
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        let key = format!("{table}{}", key.trim());
        let (key, value) = (key.as_str(), value.trim());
        if key == "ray_object" {
            for part in ["origin", "direction"] {
                let start = value.find(&format!("{part} = [")).unwrap() + part.len() + 3;
                let end = start + value[start..].find(']').unwrap();
                for (k, x) in items(&value[start..=end]).into_iter().enumerate() {
                    out.insert(format!("ray_object.{part}.{k}"), x);
                }
            }
        } else if value.starts_with("[[") {
            for (k, x) in items(value).into_iter().enumerate() {
                out.insert(format!("{key}.{}.{}", k / 4, k % 4), x);
            }
        } else if value.starts_with('[') {
            for (k, x) in items(value).into_iter().enumerate() {
                out.insert(format!("{key}.{k}"), x);
            }
        } else if let Some(vector) = value
            .strip_prefix('"')
            .and_then(|v| v.strip_suffix('"'))
            .filter(|v| {
                v.starts_with('(')
                    || v.contains(';')
                    || v.starts_with('#')
                    || v.starts_with("rgb(")
                    // A vector with the unit vectors, "7√2/10 i + √2/10 j".
                    || ((key.contains("normal_") || key.contains("point_"))
                        && v.ends_with(['i', 'j', 'k']))
                    // "none" for a point or a normal, in its first box.
                    || (*v == "none" && (key.contains("normal_") || key.contains("point_")))
            })
        {
            // A vector typed in one string (a colour's #rrggbb too) is pasted into the
            // step's first box.
            out.insert(format!("{key}.0"), vector.to_owned());
        } else {
            out.insert(key.to_owned(), items(value).join(""));
        }
    }
    out
}

/// Whether the page driver is here (see `common::page_driver`).
fn driver() -> bool {
    crate::common::page_driver()
}

/// Runs tests/page/drive.mjs on a page with these cases' inputs.
fn drive(page: &Path, inputs: &[BTreeMap<String, String>], screenshot: Option<&Path>) -> Value {
    drive_repeated(page, inputs, 1, screenshot)
}

/// [`drive`] on many pages in one browser (a browser's start costs more than a page's
/// checks): each page's result, in order.
fn drive_pages(pages: &[(PathBuf, Vec<BTreeMap<String, String>>)]) -> Vec<Value> {
    let request = serde_json::json!({
        "pages": pages
            .iter()
            .map(|(page, inputs)| serde_json::json!({
                "page": page.display().to_string(),
                "cases": inputs
                    .iter()
                    .map(|i| serde_json::json!({ "inputs": i, "repeat": 1 }))
                    .collect::<Vec<_>>(),
            }))
            .collect::<Vec<_>>(),
    });
    let out = crate::common::page_script("drive.mjs", &request);
    out["pages"].as_array().unwrap().clone()
}

/// The same, each case's answers checked `repeat` times on one page load (its tries).
fn drive_repeated(
    page: &Path,
    inputs: &[BTreeMap<String, String>],
    repeat: usize,
    screenshot: Option<&Path>,
) -> Value {
    let mut request = serde_json::json!({
        "page": page.display().to_string(),
        "cases": inputs
            .iter()
            .map(|i| serde_json::json!({ "inputs": i, "repeat": repeat }))
            .collect::<Vec<_>>(),
    });
    if let Some(shot) = screenshot {
        request["screenshot"] = Value::from(shot.display().to_string());
    }
    crate::common::page_script("drive.mjs", &request)
}

/// Nothing given away (#30): a page shows a step's expected value only as `--reveal`
/// says — never, whatever is typed; after three tries of the step by default; from the
/// first try with `always`; and every value once the correction is open. Situation A's t
/// is 3 − 2√10/5 ≈ 1.735; the student types 4.26 (the second root) four times.
#[test]
fn the_page_shows_an_expected_value_only_as_the_teacher_says() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let expected = "1,735";
    let wrong = BTreeMap::from([("t".to_owned(), "4,26".to_owned())]);
    for (policy, first_shown) in [("never", None), ("after:3", Some(2)), ("always", Some(0))] {
        let out = raysteps(&["exercise", "--steps", "t", "--reveal", policy]);
        assert!(out.status.success(), "{policy}");
        let page = dir
            .path()
            .join(format!("{}.html", policy.replace(':', "-")));
        std::fs::write(&page, &out.stdout).unwrap();
        let result = drive_repeated(&page, std::slice::from_ref(&wrong), 4, None);
        let case = &result["cases"][0];
        let rounds = case["rounds"].as_array().unwrap();
        for (k, round) in rounds.iter().enumerate() {
            let text = round["t"]["text"].as_str().unwrap();
            assert_eq!(round["t"]["verdict"], "wrong", "{policy} {k}: {text}");
            let shown = first_shown.is_some_and(|first| k >= first);
            assert_eq!(
                text.contains(expected),
                shown,
                "{policy}, try {}: {text}",
                k + 1
            );
        }
        match policy {
            "never" => assert!(case["opened"].is_null()),
            _ => {
                let text = case["opened"]["t"]["text"].as_str().unwrap();
                assert!(text.contains(expected), "{policy}, correction open: {text}");
            }
        }
    }
}

/// The illumination's errors carried forward on the page as in check (#30; see
/// shading.rs's test of the same answers on the book's default world: with n = (0, 0, 1),
/// ℓ·n ≈ −0,5369 follows from their ℓ and n, a black diffuse term from their ℓ·n, and the
/// colour (0,08 ; 0,1 ; 0,06) from their three terms).
#[test]
fn the_page_carries_the_illuminations_errors_forward() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let steps = "shading.normalv,shading.lights.0.lightv,shading.lights.0.light_dot_normal,\
                 shading.lights.0.ambient,shading.lights.0.diffuse,shading.lights.0.specular,\
                 shading.colour";
    let out = raysteps(&[
        "exercise",
        "tests/answers/problems/book-world.toml",
        "--steps",
        steps,
        "--lang",
        "en",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let page = dir.path().join("page.html");
    std::fs::write(&page, &out.stdout).unwrap();
    let vector = |name: &str, v: [&str; 3]| -> Vec<(String, String)> {
        (0..3)
            .map(|k| (format!("{name}.{k}"), v[k].to_owned()))
            .collect()
    };
    let mut typed: BTreeMap<String, String> = BTreeMap::new();
    typed.extend(vector("shading.normalv", ["0", "0", "1"]));
    typed.extend(vector(
        "shading.lights.0.lightv",
        ["-0.5966", "0.5966", "-0.5369"],
    ));
    typed.insert("shading.lights.0.light_dot_normal".into(), "-0.5369".into());
    typed.extend(vector("shading.lights.0.ambient", ["0.08", "0.1", "0.06"]));
    typed.extend(vector("shading.lights.0.diffuse", ["0", "0", "0"]));
    typed.extend(vector("shading.lights.0.specular", ["0", "0", "0"]));
    typed.extend(vector("shading.colour", ["0.08", "0.1", "0.06"]));
    let result = drive(&page, &[typed], None);
    assert_eq!(result["errors"], serde_json::json!([]));
    let steps = &result["cases"][0]["steps"];
    let t = raysteps::document::strings(raysteps::problem::Lang::En, None).unwrap();
    let consistent = |from: &str| t["check_consistent"].replace("STEPS", from);
    for (step, from) in [
        (
            "shading.lights.0.light_dot_normal",
            "shading.lights.0.lightv, shading.normalv",
        ),
        (
            "shading.lights.0.diffuse",
            "shading.lights.0.light_dot_normal",
        ),
        (
            "shading.colour",
            "shading.lights.0.ambient, shading.lights.0.diffuse, shading.lights.0.specular",
        ),
    ] {
        let text = steps[step]["text"].as_str().unwrap();
        assert_eq!(steps[step]["verdict"], "wrong", "{step}: {text}");
        assert!(text.contains(&consistent(from)), "{step}: {text}");
    }
    assert_eq!(steps["shading.lights.0.ambient"]["verdict"], "right");
}

/// A unit after a number is read past on the page as in check (#30): "1,735 s" is right,
/// and the page says the unit is not expected.
#[test]
fn the_page_reads_past_a_unit_and_says_so() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = raysteps(&["exercise", "--steps", "t,point_world", "--lang", "en"]);
    assert!(out.status.success());
    let page = dir.path().join("page.html");
    std::fs::write(&page, &out.stdout).unwrap();
    let typed = BTreeMap::from(
        [
            ("t", "1,735 s"),
            ("point_world.0", "(-0,470 cm ; 2,265 cm ; 0 cm)"),
        ]
        .map(|(k, v)| (k.to_owned(), v.to_owned())),
    );
    let result = drive(&page, &[typed], None);
    assert_eq!(result["errors"], serde_json::json!([]));
    let steps = &result["cases"][0]["steps"];
    for (step, unit) in [("t", "s"), ("point_world", "cm")] {
        let text = steps[step]["text"].as_str().unwrap();
        assert_eq!(steps[step]["verdict"], "right", "{step}: {text}");
        assert!(
            text.contains(&format!("the unit “{unit}” is not expected")),
            "{step}: {text}"
        );
    }
}

/// Each step's feedback is wrong, and says it is consistent with the steps given (in the
/// catalogue's words), or says nothing of the kind for `None`.
fn assert_carried(steps: &Value, t: &raysteps::document::Strings, cases: &[(&str, Option<&str>)]) {
    let lead = t["check_consistent"].split("STEPS").next().unwrap();
    for (step, from) in cases {
        let text = steps[step]["text"].as_str().unwrap();
        assert_eq!(steps[step]["verdict"], "wrong", "{step}: {text}");
        match from {
            Some(from) => assert!(
                text.contains(&t["check_consistent"].replace("STEPS", from)),
                "{step}: {text}"
            ),
            None => assert!(!text.contains(lead), "{step}: {text}"),
        }
    }
}

/// Errors carried forward on the page too (#30), as `check` judges them: Situation A with
/// C = 4,5 and the steps worked on from it (by hand: Δ = 2,8125, t ≈ 1,658, the point
/// (−0,3167 ; 2,342 ; 0); see check.rs's test of the same answers).
#[test]
fn the_page_carries_errors_forward_as_check_does() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = raysteps(&["exercise", "--steps", "a,b,c,discriminant,t,point_world"]);
    assert!(out.status.success());
    let page = dir.path().join("page.html");
    std::fs::write(&page, &out.stdout).unwrap();
    let typed = BTreeMap::from(
        [
            ("a", "5/8"),
            ("b", "-3,75"),
            ("c", "4,5"),
            ("discriminant", "2,8125"),
            ("t", "1,658"),
            ("point_world.0", "-0,3167"),
            ("point_world.1", "2,342"),
            ("point_world.2", "0"),
        ]
        .map(|(k, v)| (k.to_owned(), v.to_owned())),
    );
    let result = drive(&page, &[typed], None);
    assert_eq!(result["errors"], serde_json::json!([]));
    let steps = &result["cases"][0]["steps"];
    let t = raysteps::document::strings(raysteps::problem::Lang::Fr, None).unwrap();
    let consistent = |from: &str| t["check_consistent"].replace("STEPS", from);
    // The mark counts them: Δ, t and the point wrong and consistent; a and b right.
    let summary = result["cases"][0]["summary"].as_str().unwrap();
    assert_eq!(
        summary,
        t["exercise_summary_consistent"]
            .replace("RIGHT", "2")
            .replace("GIVEN", "6")
            .replace("COUNT", "6")
            .replace("CONSISTENT", "3"),
    );
    assert_carried(
        steps,
        &t,
        &[
            ("discriminant", Some("a, b, c")),
            ("t", Some("a, b, discriminant")),
            ("point_world", Some("t")),
            ("c", None),
        ],
    );
    // The world normal from the student's object-space normal, as check judges it (see
    // check.rs: from n_o = (1, 0, 0), (0,7071 ; 0,7071 ; 0)); a page that does not ask the
    // object-space normal holds no matrix to do it with.
    let out = raysteps(&["exercise", "--steps", "normal_object,normal_world"]);
    assert!(out.status.success());
    std::fs::write(&page, &out.stdout).unwrap();
    let typed = BTreeMap::from(
        [
            ("normal_object.0", "1"),
            ("normal_object.1", "0"),
            ("normal_object.2", "0"),
            ("normal_world.0", "0,7071"),
            ("normal_world.1", "0,7071"),
            ("normal_world.2", "0"),
        ]
        .map(|(k, v)| (k.to_owned(), v.to_owned())),
    );
    let result = drive(&page, &[typed], None);
    let text = result["cases"][0]["steps"]["normal_world"]["text"]
        .as_str()
        .unwrap()
        .to_owned();
    assert!(text.contains(&consistent("normal_object")), "{text}");
    let out = raysteps(&["exercise", "--steps", "normal_world"]);
    let html = String::from_utf8(out.stdout).unwrap();
    assert!(
        html.contains("\"normal_to_world\":null"),
        "a matrix the page does not need"
    );
    // A scene's object on the page as in check (see check.rs: the example scene's sphere B
    // with C = 5,5, by hand Δ = 11 and t = (11 − √11)/10 ≈ 0,7683).
    let out = raysteps(&[
        "exercise",
        "examples/scene.toml",
        "--steps",
        "objects.2.a,objects.2.b,objects.2.c,objects.2.discriminant,objects.2.t,t",
    ]);
    assert!(out.status.success());
    std::fs::write(&page, &out.stdout).unwrap();
    let typed = BTreeMap::from(
        [
            ("objects.2.a", "5"),
            ("objects.2.b", "-11"),
            ("objects.2.c", "5,5"),
            ("objects.2.discriminant", "11"),
            ("objects.2.t", "0,7683"),
            ("t", "0,7683"),
        ]
        .map(|(k, v)| (k.to_owned(), v.to_owned())),
    );
    let result = drive(&page, &[typed], None);
    assert_eq!(result["errors"], serde_json::json!([]));
    let steps = &result["cases"][0]["steps"];
    assert_carried(
        steps,
        &t,
        &[
            ("objects.2.discriminant", Some("a, b, c")),
            ("objects.2.t", Some("a, b, discriminant")),
            ("objects.2.c", None),
            // The scene's own t, the visible hit's, carries nothing.
            ("t", None),
        ],
    );
    // The scene's point from the student's own t along the world ray (see check.rs: t =
    // 1,735, the ellipsoid's, gives (−0,470 ; 2,265 ; 0)).
    let out = raysteps(&[
        "exercise",
        "examples/scene.toml",
        "--steps",
        "t,point_world",
    ]);
    assert!(out.status.success());
    std::fs::write(&page, &out.stdout).unwrap();
    let typed = BTreeMap::from(
        [
            ("t", "1,735"),
            ("point_world.0", "-0,470"),
            ("point_world.1", "2,265"),
            ("point_world.2", "0"),
        ]
        .map(|(k, v)| (k.to_owned(), v.to_owned())),
    );
    let result = drive(&page, &[typed], None);
    let text = result["cases"][0]["steps"]["point_world"]["text"]
        .as_str()
        .unwrap()
        .to_owned();
    assert!(text.contains(&consistent("t")), "{text}");
    // The visible hit from the student's own objects' t's (see check.rs: 1,735, 1,9 and 6
    // give t = 1,735 and the first hit 1, consistent, no slip of their own named).
    let out = raysteps(&[
        "exercise",
        "examples/scene.toml",
        "--steps",
        "objects.1.t,objects.2.t,objects.3.t,first_hit,t",
    ]);
    assert!(out.status.success());
    std::fs::write(&page, &out.stdout).unwrap();
    let typed = BTreeMap::from(
        [
            ("objects.1.t", "1,735"),
            ("objects.2.t", "1,9"),
            ("objects.3.t", "6"),
            ("first_hit", "1"),
            ("t", "1,735"),
        ]
        .map(|(k, v)| (k.to_owned(), v.to_owned())),
    );
    let result = drive(&page, &[typed], None);
    let steps = &result["cases"][0]["steps"];
    for step in ["t", "first_hit"] {
        let text = steps[step]["text"].as_str().unwrap();
        assert_eq!(steps[step]["verdict"], "wrong", "{step}: {text}");
        assert!(
            text.contains(&consistent("objects.1.t, objects.2.t, objects.3.t")),
            "{step}: {text}"
        );
        assert!(steps[step]["mistake"].is_null(), "{step}: {}", steps[step]);
    }
}

/// Every step an answers file can name on the page (the page has no `hit` field: a miss is
/// answered "aucune" in t).
const PAGE_STEPS: &str = "object_to_world,world_to_object,ray_object,a,b,c,discriminant,t,point_object,point_world,normal_object,normal_world";

#[test]
fn the_page_judges_as_check_does_and_asks_nothing_of_the_network() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let cases = corpus();
    let mut groups: BTreeMap<(PathBuf, Option<String>), Vec<&Case>> = BTreeMap::new();
    // The page has no field for `hit` (its t says it), of an object or not.
    for case in cases
        .iter()
        .filter(|c| !c.expect.keys().any(|k| k == "hit" || k.ends_with(".hit")))
    {
        groups
            .entry((case.problem.clone(), case.lang.clone()))
            .or_default()
            .push(case);
    }
    // Every page is written first, then all are driven in one browser.
    let mut pages = Vec::new();
    for (k, ((problem, lang), cases)) in groups.iter().enumerate() {
        let out = dir.path().join(format!("page-{k}"));
        // A scene's page asks what its answers files give.
        let scene_steps: Vec<String> = {
            let mut all: Vec<String> = cases
                .iter()
                .flat_map(|c| c.expect.keys().cloned())
                .collect();
            all.sort();
            all.dedup();
            all
        };
        let scene_steps = scene_steps.join(",");
        // A scene, a mesh or a triangle asks what its answers give (its groups' boxes,
        // the hit triangle, u and v).
        let asks_given = [
            "scene.toml",
            "camera.toml",
            "instances.toml",
            "box-behind.toml",
            "mesh.toml",
            "triangle-bary.toml",
            "book-world.toml",
            "apex.toml",
        ];
        let steps = if asks_given.iter().any(|s| problem.ends_with(s)) {
            scene_steps.as_str()
        } else if problem.ends_with("plane.toml") {
            "numerator,denominator,t,point_world,normal_world"
        } else if problem.ends_with("cube.toml") {
            "t_min,t_max,t,point_world,normal_world"
        } else if problem.ends_with("cylinder.toml") {
            "ray_object,a,b,c,discriminant,t,point_world,normal_world"
        } else {
            PAGE_STEPS
        };
        let mut args = vec![
            "exercise".to_owned(),
            problem.display().to_string(),
            "-o".to_owned(),
            out.display().to_string(),
            "--steps".to_owned(),
            steps.to_owned(),
        ];
        if let Some(lang) = lang {
            args.extend(["--lang".to_owned(), lang.clone()]);
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let status = raysteps(&args);
        assert!(status.status.success(), "{status:?}");
        let page = out.join(format!(
            "{}.html",
            problem.file_stem().unwrap().to_string_lossy()
        ));
        let inputs: Vec<BTreeMap<String, String>> = cases.iter().map(|c| typed(&c.text)).collect();
        pages.push((page, inputs));
    }
    let results = drive_pages(&pages);
    let mut judged = 0;
    for ((page, _), (result, cases)) in pages.iter().zip(results.iter().zip(groups.values())) {
        let url = format!("file://{}", page.display());
        for request in result["requests"].as_array().unwrap() {
            assert_eq!(request.as_str().unwrap(), url, "the page asked for more");
        }
        assert_eq!(result["errors"].as_array().unwrap().len(), 0, "{result}");
        for (case, got) in cases.iter().zip(result["cases"].as_array().unwrap()) {
            let path = root()
                .join("tests/answers")
                .join(format!("{}.toml", case.name));
            let cli = cli_verdicts(case, &path);
            for (step, entry) in got["steps"].as_object().unwrap() {
                let verdict = entry["verdict"].as_str().unwrap();
                let mistakes: Vec<String> = entry["mistake"]
                    .as_str()
                    .map(|m| m.split(' ').map(str::to_owned).collect())
                    .unwrap_or_default();
                match cli.get(step) {
                    Some((want, want_mistakes)) => {
                        assert_eq!(verdict, want, "{}: {step}", case.name);
                        assert_eq!(&mistakes, want_mistakes, "{}: {step}", case.name);
                        judged += 1;
                    }
                    None => assert_eq!(verdict, "empty", "{}: {step}", case.name),
                }
            }
            // After a check the correction is offered, and shows.
            assert_eq!(got["reveal"]["before"], false);
            assert_eq!(got["reveal"]["after"], true);
            assert_eq!(got["reveal"]["correction"], true);
        }
    }
    assert!(judged >= 50, "{judged} steps judged on the page");
}

#[test]
fn the_page_reveals_as_asked_and_refuses_unknown_steps() {
    let dir = tempfile::tempdir().unwrap();
    let never = raysteps(&["exercise", "--reveal", "never"]);
    let text = String::from_utf8(never.stdout).unwrap();
    assert!(!text.contains("id=\"show-correction\""));
    assert!(!text.contains("id=\"correction\""));
    let always = raysteps(&["exercise", "--reveal", "always"]);
    let text = String::from_utf8(always.stdout).unwrap();
    assert!(text.contains("<button type=\"button\" id=\"show-correction\">"));
    let bad = raysteps(&["exercise", "--steps", "t,normal"]);
    assert_eq!(bad.status.code(), Some(2));
    let message = String::from_utf8(bad.stderr).unwrap();
    assert!(message.contains("`normal`"), "{message}");
    // `variants --format exercise`: one page per variant and an index linking them.
    let out = dir.path().join("class");
    let template = root().join("examples/variants-template.toml");
    let status = raysteps(&[
        "variants",
        &template.display().to_string(),
        "--count",
        "3",
        "--format",
        "exercise",
        "-o",
        &out.display().to_string(),
    ]);
    assert!(status.status.success(), "{status:?}");
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    for n in 1..=3 {
        let name = format!("exercise-{n:02}.html");
        assert!(index.contains(&format!("href=\"{name}\"")), "{index}");
        let page = std::fs::read_to_string(out.join(&name)).unwrap();
        assert!(page.contains(&format!("<h1>Exercice {n}</h1>")));
    }
}

/// The hints and examples of notation give nothing away (#30): the numbers they use as
/// examples (0,417; 1 + √7/3; √7/4; [0.183, 0.467, 0.641]) are none of any example problem's
/// numbers, every value of its JSON correction, to 3 significant figures.
#[test]
fn the_notation_examples_are_no_examples_answer() {
    let neutral = [
        0.417,
        1.0 + 7f64.sqrt() / 3.0,
        7f64.sqrt() / 4.0,
        0.183,
        0.467,
        0.641,
    ];
    fn values(v: &serde_json::Value, out: &mut Vec<f64>) {
        match v {
            serde_json::Value::Number(n) => out.extend(n.as_f64()),
            serde_json::Value::Array(a) => a.iter().for_each(|x| values(x, out)),
            serde_json::Value::Object(m) => m.values().for_each(|x| values(x, out)),
            _ => {}
        }
    }
    let t = raysteps::document::strings(raysteps::problem::Lang::Fr, None).unwrap();
    for key in [
        "exercise_intro",
        "check_unreadable_help",
        "check_error_empty",
    ] {
        assert!(
            t[key].contains("0,417") || t[key].contains("0.417"),
            "{key}"
        );
    }
    for (name, text) in raysteps::problem::EXAMPLES {
        let input = raysteps::problem::Input::from_toml(text, "example.toml").unwrap();
        let json = raysteps::document::render_input_text(
            &input,
            &raysteps::document::Options::new(raysteps::document::Format::Json),
        )
        .unwrap();
        let mut found = Vec::new();
        values(&serde_json::from_str(&json).unwrap(), &mut found);
        for x in found {
            for n in neutral {
                assert!(
                    (x.abs() - n).abs() > 5e-3 * n,
                    "{name}: {x} is the notation example {n}"
                );
            }
        }
    }
}

/// The page for screen readers and phones (#30): one live region (the summary), each box
/// described by its step's feedback, the boxes of a step not right marked aria-invalid,
/// the correction focused when opened, and at 390 px a vector's three boxes on one line
/// with nothing scrolling sideways.
#[test]
fn the_page_reads_well_to_a_screen_reader_and_fits_a_phone() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let problem = root().join("examples/situation-a.toml");
    let out = raysteps(&[
        "exercise",
        problem.to_str().unwrap(),
        "-o",
        dir.path().to_str().unwrap(),
        "--steps",
        "t,point_world,normal_world",
    ]);
    assert!(out.status.success(), "{out:?}");
    let page = dir.path().join("situation-a.html");
    // t wrong (the second root), the point right ((3, 4, 0) + (3 − 2√10/5)·(−2, −1, 0),
    // as worked in situation_a.rs), the normal left empty.
    let state = crate::common::page_script(
        "access.mjs",
        &serde_json::json!({
            "page": page.display().to_string(),
            "inputs": { "t": "4,26", "point_world.0": "-0,470", "point_world.1": "2,265", "point_world.2": "0" },
        }),
    );
    assert_eq!(state["live"], 1, "{state}");
    assert_eq!(state["invalid"], serde_json::json!(["t"]), "{state}");
    assert_eq!(state["described"], state["inputs"], "{state}");
    assert_eq!(state["focused"], "correction", "{state}");
    for tops in state["lines"].as_array().unwrap() {
        let tops: Vec<f64> = tops
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t.as_f64().unwrap())
            .collect();
        assert!(tops.iter().all(|t| (t - tops[0]).abs() < 1.0), "{state}");
    }
    assert_eq!(state["lines"].as_array().unwrap().len(), 2, "{state}");
    assert!(state["scroll_width"].as_f64().unwrap() <= 390.0, "{state}");
}

/// The page shows how it read each answer before its verdict (#30), as STACK does: a
/// decimal with the figures typed and the page's decimal mark, an expression's value to
/// 4 figures after "≈", "none" for no intersection — the student's own values only.
#[test]
fn the_page_says_how_it_read_each_answer() {
    if !driver() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let problem = root().join("examples/situation-a.toml");
    for (lang, t_typed, t_read, point_read) in [
        ("fr", "4,26", "lu comme 4,26", "lu comme −0,470 ; 2,265 ; 0"),
        (
            "en",
            "3 + 2√10/5",
            "read as ≈ 4.265",
            "read as −0.470 ; 2.265 ; 0",
        ),
    ] {
        let out_dir = dir.path().join(lang);
        let out = raysteps(&[
            "exercise",
            problem.to_str().unwrap(),
            "-o",
            out_dir.to_str().unwrap(),
            "--steps",
            "t,point_world",
            "--lang",
            lang,
        ]);
        assert!(out.status.success(), "{out:?}");
        let page = out_dir.join("situation-a.html");
        let inputs = BTreeMap::from([
            ("t".to_owned(), t_typed.to_owned()),
            (
                "point_world.0".to_owned(),
                if lang == "fr" { "-0,470" } else { "-0.470" }.to_owned(),
            ),
            (
                "point_world.1".to_owned(),
                if lang == "fr" { "2,265" } else { "2.265" }.to_owned(),
            ),
            ("point_world.2".to_owned(), "0".to_owned()),
        ]);
        let result = drive(&page, &[inputs], None);
        let steps = &result["cases"][0]["steps"];
        let text = |step: &str| steps[step]["text"].as_str().unwrap().to_owned();
        assert!(text("t").starts_with(t_read), "{}", text("t"));
        assert!(
            text("point_world").starts_with(point_read),
            "{}",
            text("point_world")
        );
    }
}
