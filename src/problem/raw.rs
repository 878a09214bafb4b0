//! The problem file as written: serde's types for its tables, each value with its span,
//! and the visitors that read a number (an integer, a decimal taken from its text, or an
//! exact expression string) or a scale (one number or three). Nothing here is validated;
//! the reader does that.

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::fmt;
use toml::Spanned;

// ------------------------------------------------------------------ the file, as written

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawProblem {
    pub(super) title: Option<Spanned<RawText>>,
    pub(super) statement: Option<Spanned<RawText>>,
    pub(super) lang: Option<Spanned<String>>,
    pub(super) object: Option<Spanned<RawObject>>,
    pub(super) objects: Option<Spanned<Vec<Spanned<RawObject>>>>,
    /// Objects or groups defined once, placed by `model = "name"` (#32).
    pub(super) models: Option<Spanned<Vec<Spanned<RawObject>>>>,
    pub(super) ray: Option<Spanned<RawRay>>,
    pub(super) camera: Option<Spanned<RawCamera>>,
    pub(super) lights: Option<Spanned<Vec<Spanned<RawLight>>>>,
    pub(super) trace: Option<Spanned<RawTrace>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTrace {
    pub(super) depth: Spanned<Number>,
}

/// The most bounces a reflected ray may be followed: each is worked in full.
pub const MAX_DEPTH: u32 = 5;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLight {
    pub(super) position: Spanned<Vec<Spanned<Number>>>,
    pub(super) intensity: Option<Spanned<Vec<Spanned<Number>>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMaterial {
    pub(super) colour: Option<Spanned<Vec<Spanned<Number>>>>,
    pub(super) ambient: Option<Spanned<Number>>,
    pub(super) diffuse: Option<Spanned<Number>>,
    pub(super) specular: Option<Spanned<Number>>,
    pub(super) shininess: Option<Spanned<Number>>,
    pub(super) reflective: Option<Spanned<Number>>,
    pub(super) transparency: Option<Spanned<Number>>,
    pub(super) refractive_index: Option<Spanned<Number>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCamera {
    pub(super) from: Spanned<Vec<Spanned<Number>>>,
    pub(super) to: Spanned<Vec<Spanned<Number>>>,
    pub(super) up: Spanned<Vec<Spanned<Number>>>,
    pub(super) fov: Spanned<Number>,
    pub(super) size: Spanned<Vec<Spanned<Number>>>,
    pub(super) pixel: Spanned<Vec<Spanned<Number>>>,
}

/// The visits of a number (integer, float, string), each read by [`NumberVisitor`] and
/// wrapped by `$wrap`, for a visitor that also takes other kinds of value.
macro_rules! visit_numbers {
    ($wrap:path) => {
        fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
            NumberVisitor.visit_i64(v).map($wrap)
        }

        fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
            NumberVisitor.visit_u64(v).map($wrap)
        }

        fn visit_i128<E: de::Error>(self, v: i128) -> Result<Self::Value, E> {
            NumberVisitor.visit_i128(v).map($wrap)
        }

        fn visit_u128<E: de::Error>(self, v: u128) -> Result<Self::Value, E> {
            NumberVisitor.visit_u128(v).map($wrap)
        }

        fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
            NumberVisitor.visit_f64(v).map($wrap)
        }

        fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
            NumberVisitor.visit_str(v).map($wrap)
        }
    };
}

/// The `[object]` table: the shape's name, its placement, and the keys the shape reads.
pub(super) struct RawObject {
    pub(super) name: Option<Spanned<String>>,
    pub(super) material: Option<Spanned<RawMaterial>>,
    pub(super) shape: Option<Spanned<String>>,
    pub(super) scale: Option<Spanned<ScaleSpec>>,
    pub(super) rotate: Option<Spanned<Vec<Spanned<Number>>>>,
    pub(super) translate: Option<Spanned<Vec<Spanned<Number>>>>,
    pub(super) transform: Option<Spanned<Vec<Spanned<RawStep>>>>,
    /// A group's objects (`shape = "group"`).
    pub(super) children: Option<Spanned<Vec<Spanned<RawObject>>>>,
    /// The model an instance places (`model = "name"`).
    pub(super) model: Option<Spanned<String>>,
    /// Every other key, with the place of its name, for the shape to read.
    pub(super) params: Vec<(Spanned<String>, Spanned<Value>)>,
}

pub(super) struct RawObjectVisitor;

impl<'de> Visitor<'de> for RawObjectVisitor {
    type Value = RawObject;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a table with `shape` and the object's placement")
    }

    fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<RawObject, A::Error> {
        fn once<T, E: de::Error>(slot: &mut Option<T>, key: &str, value: T) -> Result<(), E> {
            if slot.replace(value).is_some() {
                return Err(E::custom(format!("duplicate key `{key}`")));
            }
            Ok(())
        }
        let mut object = RawObject {
            name: None,
            material: None,
            shape: None,
            scale: None,
            rotate: None,
            translate: None,
            transform: None,
            children: None,
            model: None,
            params: Vec::new(),
        };
        while let Some(key) = map.next_key::<Spanned<String>>()? {
            match key.get_ref().as_str() {
                "name" => once(&mut object.name, "name", map.next_value()?)?,
                "material" => once(&mut object.material, "material", map.next_value()?)?,
                "shape" => once(&mut object.shape, "shape", map.next_value()?)?,
                "scale" => once(&mut object.scale, "scale", map.next_value()?)?,
                "rotate" => once(&mut object.rotate, "rotate", map.next_value()?)?,
                "translate" => once(&mut object.translate, "translate", map.next_value()?)?,
                "transform" => once(&mut object.transform, "transform", map.next_value()?)?,
                "children" => once(&mut object.children, "children", map.next_value()?)?,
                "model" => once(&mut object.model, "model", map.next_value()?)?,
                _ => {
                    let value = map.next_value()?;
                    object.params.push((key, value));
                }
            }
        }
        Ok(object)
    }
}

impl<'de> Deserialize<'de> for RawObject {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<RawObject, D::Error> {
        d.deserialize_map(RawObjectVisitor)
    }
}

/// A shape's parameter as the file gives it: a number, a list, or something else (named
/// for the error).
pub(super) enum Value {
    Number(Number),
    Bool(bool),
    List(Vec<Spanned<Value>>),
    Other(&'static str),
}

pub(super) struct ValueVisitor;

impl<'de> Visitor<'de> for ValueVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or a list of numbers")
    }

    visit_numbers!(Value::Number);

    fn visit_bool<E: de::Error>(self, b: bool) -> Result<Value, E> {
        Ok(Value::Bool(b))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element()? {
            items.push(item);
        }
        Ok(Value::List(items))
    }

    fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        while map
            .next_entry::<de::IgnoredAny, de::IgnoredAny>()?
            .is_some()
        {}
        Ok(Value::Other("a table"))
    }
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
        d.deserialize_any(ValueVisitor)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRay {
    pub(super) origin: Spanned<Vec<Spanned<Number>>>,
    pub(super) direction: Spanned<Vec<Spanned<Number>>>,
}

#[derive(Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub(super) enum RawStep {
    Scale(ScaleSpec),
    Translate(Vec<Spanned<Number>>),
    RotateX(Spanned<Number>),
    RotateY(Spanned<Number>),
    RotateZ(Spanned<Number>),
    Shear(Vec<Spanned<Number>>),
}

/// A text as the file gives it: a string, or a table of languages.
#[derive(Deserialize)]
#[serde(untagged)]
pub(super) enum RawText {
    Plain(String),
    Languages(std::collections::BTreeMap<String, String>),
}

/// A number as TOML gives it; a float's exact value is read again from its text.
#[derive(Clone)]
pub(super) enum Number {
    Int(i64),
    Float,
    Text(String),
}

pub(super) struct NumberVisitor;

impl<'de> Visitor<'de> for NumberVisitor {
    type Value = Number;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number, or a string holding an exact expression such as \"sqrt(2)/2\"")
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Number, E> {
        Ok(Number::Int(v))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Number, E> {
        Ok(i64::try_from(v).map_or_else(|_| Number::Text(v.to_string()), Number::Int))
    }

    fn visit_i128<E: de::Error>(self, v: i128) -> Result<Number, E> {
        // Past i64: read exactly, as the expression of its digits.
        Ok(Number::Text(v.to_string()))
    }

    fn visit_u128<E: de::Error>(self, v: u128) -> Result<Number, E> {
        Ok(Number::Text(v.to_string()))
    }

    fn visit_f64<E: de::Error>(self, _: f64) -> Result<Number, E> {
        Ok(Number::Float)
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Number, E> {
        Ok(Number::Text(v.to_owned()))
    }
}

impl<'de> Deserialize<'de> for Number {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Number, D::Error> {
        d.deserialize_any(NumberVisitor)
    }
}

/// `scale = 2` or `scale = [3, 2, 1]`.
pub(super) enum ScaleSpec {
    Uniform(Number),
    Axes(Vec<Spanned<Number>>),
}

pub(super) struct ScaleVisitor;

impl<'de> Visitor<'de> for ScaleVisitor {
    type Value = ScaleSpec;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("one number for a uniform scale, or three numbers [x, y, z]")
    }

    visit_numbers!(ScaleSpec::Uniform);

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<ScaleSpec, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element()? {
            items.push(item);
        }
        Ok(ScaleSpec::Axes(items))
    }
}

impl<'de> Deserialize<'de> for ScaleSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<ScaleSpec, D::Error> {
        d.deserialize_any(ScaleVisitor)
    }
}
