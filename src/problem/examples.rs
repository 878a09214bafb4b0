//! The built-in examples, by name: the files of `examples/`, each a problem file a
//! teacher can start from (`raysteps example NAME`).

/// The file of the built-in Situation A, also printed by `raysteps example`.
pub const SITUATION_A_TOML: &str = include_str!("../../examples/situation-a.toml");

/// The built-in examples, by name: the files of `examples/`.
pub const EXAMPLES: &[(&str, &str)] = &[
    ("situation-a", SITUATION_A_TOML),
    ("plane", include_str!("../../examples/plane.toml")),
    ("cube", include_str!("../../examples/cube.toml")),
    ("cylinder", include_str!("../../examples/cylinder.toml")),
    ("cone", include_str!("../../examples/cone.toml")),
    ("triangle", include_str!("../../examples/triangle.toml")),
    ("mesh", include_str!("../../examples/mesh.toml")),
    ("group", include_str!("../../examples/group.toml")),
    ("instances", include_str!("../../examples/instances.toml")),
    ("arm", include_str!("../../examples/arm.toml")),
    ("scene", include_str!("../../examples/scene.toml")),
    ("camera", include_str!("../../examples/camera.toml")),
    ("lit", include_str!("../../examples/lit.toml")),
    ("image", include_str!("../../examples/image.toml")),
    ("mirror", include_str!("../../examples/mirror.toml")),
    ("glass", include_str!("../../examples/glass.toml")),
    ("miss", include_str!("../../examples/miss.toml")),
    ("tangent", include_str!("../../examples/tangent.toml")),
    (
        "two-rotations",
        include_str!("../../examples/two-rotations.toml"),
    ),
];
