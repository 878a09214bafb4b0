//! The camera's image worked pixel by pixel (`solve --pixels`, #42 item 5): The Ray Tracer
//! Challenge's default world seen by its published camera gives its published colour at
//! pixel (5, 5); the sphere covers the five pixels worked out by hand from its angular
//! size, and the grid has a row per image row; every pixel's 8-bit colour is the camera
//! image's (`render --camera`); an image past 16 × 12, or a file with no camera, is one sentence,
//! exit 2.

use crate::common::raysteps_command;

fn run(args: &[&str]) -> std::process::Output {
    raysteps_command().args(args).output().unwrap()
}

/// The book's default world (chapter 7): the light at (−10, 10, −10), a sphere of colour
/// (0.8, 1.0, 0.6), diffuse 0.7, specular 0.2, and one of scale 0.5 inside it; its camera
/// test "Rendering a world with a camera": 11 × 11 pixels, field of view π/2, from
/// (0, 0, −5) towards the origin.
const BOOK_WORLD: &str = "[[objects]]\nshape = \"sphere\"\n\
    material = { colour = [0.8, 1.0, 0.6], diffuse = 0.7, specular = 0.2 }\n\
    [[objects]]\nshape = \"sphere\"\nscale = 0.5\n\
    [[lights]]\nposition = [-10, 10, -10]\n\
    [camera]\nfrom = [0, 0, -5]\nto = [0, 0, 0]\nup = [0, 1, 0]\nfov = 90\nsize = [11, 11]\npixel = [0, 0]\n";

fn pixels(toml: &str, dir: &std::path::Path) -> Vec<serde_json::Value> {
    let path = dir.join("scene.toml");
    std::fs::write(&path, toml).unwrap();
    let o = run(&[
        "solve",
        path.to_str().unwrap(),
        "--pixels",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    json["pixels"].as_array().unwrap().clone()
}

#[test]
fn the_books_default_world_gives_its_published_pixel_and_the_sphere_covers_five_pixels() {
    let dir = tempfile::tempdir().unwrap();
    let all = pixels(BOOK_WORLD, dir.path());
    assert_eq!(all.len(), 121);
    let at = |x: u64, y: u64| {
        all.iter()
            .find(|p| p["x"] == x && p["y"] == y)
            .unwrap()
            .clone()
    };
    // The book: image.pixel_at(5, 5) = color(0.38066, 0.47583, 0.2855).
    let centre = at(5, 5);
    let colour: Vec<f64> = centre["colour"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["value"].as_f64().unwrap())
        .collect();
    for (got, book) in colour.iter().zip([0.38066, 0.47583, 0.2855]) {
        assert!((got - book).abs() < 5e-6, "{colour:?}");
    }
    // From (0, 0, −5) the ray meets the unit sphere's front at z = −1: t = 4.
    assert_eq!(centre["t"]["exact"], "4");
    assert_eq!(centre["object"], 0);
    // The sphere subtends asin(1/5) ≈ 11.5° about the axis; a pixel's centre is 2/11 of
    // the half-image off per step, at atan(2/11) ≈ 10.3° one step away, atan(2√2/11) ≈
    // 14.4° diagonally: the centre and its four neighbours see it, no other pixel.
    let seen: Vec<(u64, u64)> = all
        .iter()
        .filter(|p| !p["object"].is_null())
        .map(|p| (p["x"].as_u64().unwrap(), p["y"].as_u64().unwrap()))
        .collect();
    assert_eq!(seen, [(5, 4), (4, 5), (5, 5), (6, 5), (5, 6)]);
    // A pixel that sees nothing is black.
    assert_eq!(at(0, 0)["rgb8"], serde_json::json!([0, 0, 0]));
    // The document's grid: a header, its rule, and one line per row of the image, each
    // with its row's label and eleven cells.
    let scene = dir.path().join("scene.toml");
    let o = run(&["solve", scene.to_str().unwrap(), "--pixels", "--lang", "en"]);
    let text = String::from_utf8_lossy(&o.stdout);
    let grid: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.contains("The image, pixel by pixel"))
        .filter(|l| l.starts_with('|'))
        .collect();
    assert_eq!(grid.len(), 2 + 11, "{grid:?}");
    assert!(
        grid[2..]
            .iter()
            .all(|row| row.matches('|').count() == 11 + 2)
    );
    assert_eq!(grid[2 + 5].matches("1 `#").count(), 3, "{}", grid[7]);
}

#[test]
fn every_pixels_colour_is_the_camera_images() {
    let dir = tempfile::tempdir().unwrap();
    // The example scene at 8 × 6, its ellipsoid not turned and its camera upright: the
    // exact arithmetic of 30° in all 48 pixels' shading takes some 20 s in a debug build.
    let example = String::from_utf8(run(&["example", "image"]).stdout).unwrap();
    let small = example
        .replace("size = [160, 120]", "size = [8, 6]")
        .replace("pixel = [80, 72]", "pixel = [4, 3]")
        .replace("rotate = [0, 0, 30]\n", "")
        .replace("up = [0, 1, 0.5]", "up = [0, 1, 0]");
    assert_ne!(small, example);
    let all = pixels(&small, dir.path());
    assert_eq!(all.len(), 48);
    let ppm = dir.path().join("image.ppm");
    let scene = dir.path().join("scene.toml");
    let o = run(&[
        "render",
        "--camera",
        scene.to_str().unwrap(),
        "-o",
        ppm.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let image = std::fs::read_to_string(&ppm).unwrap();
    let numbers: Vec<u32> = image
        .lines()
        .filter(|l| !l.starts_with('#'))
        .flat_map(str::split_whitespace)
        .skip(1)
        .map(|w| w.parse().unwrap())
        .collect();
    let (width, height) = (numbers[0], numbers[1]);
    assert_eq!((width, height), (8, 6));
    let bytes = &numbers[3..];
    let mut objects = std::collections::BTreeSet::new();
    for p in &all {
        let (x, y) = (
            p["x"].as_u64().unwrap() as usize,
            p["y"].as_u64().unwrap() as usize,
        );
        let rgb: Vec<u32> = p["rgb8"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_u64().unwrap() as u32)
            .collect();
        let k = 3 * (y * 8 + x);
        // The camera image is traced in f32: one 8-bit step of its rounding.
        for c in 0..3 {
            assert!(
                rgb[c].abs_diff(bytes[k + c]) <= 1,
                "pixel ({x}, {y}): {rgb:?} worked, {:?} in the image",
                &bytes[k..k + 3]
            );
        }
        objects.insert(p["object"].to_string());
    }
    assert!(objects.len() >= 3, "{objects:?}");
}

#[test]
fn an_image_too_large_or_no_camera_is_one_sentence_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.toml");
    std::fs::write(
        &path,
        BOOK_WORLD.replace("size = [11, 11]", "size = [17, 12]"),
    )
    .unwrap();
    let o = run(&["solve", path.to_str().unwrap(), "--pixels", "--lang", "en"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("16 × 12") && err.contains("17 × 12"), "{err}");
    let o = run(&["solve", "--pixels", "--lang", "en"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("[camera]"));
}
