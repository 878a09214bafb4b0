//! `vectors`: a problem's test vectors, or a random suite's, as Gherkin, JSON or pytest.

use super::*;
use crate::class::vectors::{self, Suite, VectorsError, random};
use crate::cli::VectorsFormat;

/// The sentence for a problem with no vectors.
fn refused(e: VectorsError, problem: &crate::problem::Problem, shown: &str) -> Failure {
    match e {
        VectorsError::Solve(e) => Failure::from(document::precision::solve_error(
            problem,
            &Options {
                file: shown.to_owned(),
                ..Options::new(document::Format::Json)
            },
            e,
        )),
        VectorsError::Mesh => bad_input(tr!(
            "{file}: an obj mesh has no test vectors (its triangles are a mesh's, not the book's functions'); give one shape and a ray",
            file = shown
        )),
        VectorsError::MeshMissed => bad_input(tr!(
            "{file}: the ray misses every triangle of the mesh, and a mesh's vectors are its hit triangle's; give a ray that meets it",
            file = shown
        )),
        VectorsError::Angle(angle) => bad_input(tr!(
            "{file}: the angle {angle}° is not a rational number of degrees, and test vectors give every angle exactly in radians; give it as a fraction",
            file = shown,
            angle
        )),
    }
}

pub(super) fn run(args: cli::VectorsArgs) -> Result<(), Failure> {
    let cli::VectorsArgs {
        file,
        format,
        random: count,
        seed,
        kinds,
        lang,
        output,
        force,
    } = args;
    let (suite, lang, stem) = match count {
        Some(n) => {
            let kinds: Vec<String> =
                kinds.unwrap_or_else(|| random::KINDS.iter().map(|k| (*k).to_owned()).collect());
            let mut chosen: Vec<&str> = Vec::new();
            for k in &kinds {
                let Some(kind) = random::KINDS.iter().find(|r| **r == k.as_str()) else {
                    return Err(bad_input(tr!(
                        "unknown kind `{kind}`{hint}; the kinds are {kinds}",
                        kind = k,
                        hint = crate::lang::hint(k, &random::KINDS),
                        kinds = random::KINDS.join(", ")
                    )));
                };
                chosen.push(kind);
            }
            let lang = lang.unwrap_or_default();
            let progress = crate::progress::Progress::start(n, "problems");
            let mut problems = Vec::with_capacity(n as usize);
            let mut scenes = Vec::new();
            for i in 0..n as usize {
                let name = format!("random-{}", i + 1);
                match random::problem(seed, i, &chosen) {
                    Some((crate::problem::Input::Problem(problem), case)) => {
                        if let Ok(v) = vectors::problem_vectors(&problem, &name, case, lang) {
                            problems.push(v);
                        }
                    }
                    Some((crate::problem::Input::Scene(scene), case)) => {
                        if let Ok((objects, mut v)) =
                            vectors::scene::scene_vectors(&scene, &name, lang)
                        {
                            v.case = case.map(str::to_owned);
                            problems.extend(objects);
                            scenes.push(v);
                        }
                    }
                    None => {}
                }
                progress.step();
            }
            (
                Suite {
                    seed: Some(seed),
                    problems,
                    scenes,
                },
                lang,
                format!("vectors-{seed}"),
            )
        }
        None => {
            let (input, stem, shown) = load_input(file.as_deref())?;
            let lang = lang.or(input.lang()).unwrap_or_default();
            let suite = match &input {
                crate::problem::Input::Problem(problem) => Suite {
                    seed: None,
                    problems: vec![
                        vectors::mesh_vectors(problem, &stem, lang)
                            .map_err(|e| refused(e, problem, &shown))?,
                    ],
                    scenes: Vec::new(),
                },
                crate::problem::Input::Scene(scene) => {
                    let (problems, scene) = vectors::scene::scene_vectors(scene, &stem, lang)
                        .map_err(|e| {
                            let options = Options {
                                file: shown.clone(),
                                ..Options::new(document::Format::Json)
                            };
                            Failure::from(document::scene::scene_error(scene, &options, e))
                        })?;
                    Suite {
                        seed: None,
                        problems,
                        scenes: vec![scene],
                    }
                }
            };
            (suite, lang, stem)
        }
    };
    let t = document::strings(lang, None)?;
    let (text, extension) = match format {
        VectorsFormat::Gherkin => (vectors::gherkin::feature(&suite, &t), "feature"),
        VectorsFormat::Pytest => (vectors::pytest::file(&suite, &t), "py"),
        VectorsFormat::Json => (
            crate::contract::Versioned::new(&suite)
                .pretty()
                .map_err(|e| internal(e.to_string()))?,
            "json",
        ),
    };
    match output {
        None => {
            say_raw!("{text}");
            Ok(())
        }
        Some(path) => {
            let (dir, name) = split_path(&path, &format!("{stem}.{extension}"));
            write_all(
                &dir,
                &format!("vectors:{name}"),
                &[(name.clone(), text.as_bytes())],
                force,
                &inputs(file.as_deref()),
            )
        }
    }
}
