//! `render`: a problem's figure, or with `--camera` its camera's image (PNG, or PPM at the camera's size), written to a file.

use super::*;

pub(super) fn run(args: cli::RenderArgs) -> Result<(), Failure> {
    let cli::RenderArgs {
        file,
        output,
        size,
        lang,
        camera,
        force,
    } = args;
    let (input, _, shown) = load_input(file.as_deref())?;
    let options = Options {
        lang,
        file: shown,
        figure_size: size,
        ..Options::new(document::Format::Json)
    };
    let ppm = output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ppm"));
    let bytes = match (camera, ppm) {
        (true, true) => document::CameraImage::of(&input, &options)?
            .image()
            .to_ppm(),
        (true, false) => document::camera_image_png(&input, &options)?,
        (false, true) => {
            return Err(bad_input(tr!(
                "a .ppm file holds a camera's image: add --camera, or name the figure .png"
            )));
        }
        (false, false) => document::input_figure_png(&input, &options)?,
    };
    let (dir, name) = split_path(&output, "figure.png");
    write_all(
        &dir,
        "render",
        &[(name, &bytes)],
        force,
        &inputs(file.as_deref()),
    )
}
