//! The first non-finite number in any [`Serialize`] value, with its path (`envelope.max_field_ratio`,
//! `cycles[2].e_in`): a serializer that writes nothing and stops at the first NaN or ±∞, so that
//! every report built from serde types is checked by one walk of the same fields its JSON
//! writes.

use serde::ser::{self, Serialize};
use std::fmt;

/// A non-finite number found at `path` (dotted keys, `[i]` for sequence items).
#[derive(Debug)]
pub(crate) struct Found {
    pub path: String,
    pub value: f64,
}

/// Why the walk stopped: a number that is not finite, or serde's own error (not ours to judge:
/// the JSON writer reports it).
#[derive(Debug)]
pub(crate) enum Stop {
    NonFinite(Found),
    Custom,
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stop::NonFinite(x) => write!(f, "{} = {}", x.path, x.value),
            Stop::Custom => f.write_str("not serialisable"),
        }
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<T: fmt::Display>(_: T) -> Self {
        Stop::Custom
    }
}

/// The walker: the path of the value being visited.
#[derive(Default)]
pub(crate) struct Walker {
    path: Vec<String>,
}

impl Walker {
    fn number(&self, value: f64) -> Result<(), Stop> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(Stop::NonFinite(Found {
                path: self.path_text(),
                value,
            }))
        }
    }

    fn path_text(&self) -> String {
        let mut s = String::new();
        for p in &self.path {
            if !s.is_empty() && !p.starts_with('[') {
                s.push('.');
            }
            s.push_str(p);
        }
        if s.is_empty() {
            "the value".into()
        } else {
            s
        }
    }

    fn visit<T: Serialize + ?Sized>(&mut self, part: String, value: &T) -> Result<(), Stop> {
        self.path.push(part);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

/// The first non-finite number in `value`, if any.
pub(crate) fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<Found> {
    let mut w = Walker::default();
    match value.serialize(&mut w) {
        Err(Stop::NonFinite(found)) => Some(found),
        _ => None,
    }
}

/// Methods of a value that holds no float.
macro_rules! nothing {
    ($($name:ident($($arg:ty),*)),* $(,)?) => {
        $( fn $name(self, $(_: $arg),*) -> Result<(), Stop> { Ok(()) } )*
    };
}

impl<'a> ser::Serializer for &'a mut Walker {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Seq<'a>;
    type SerializeTuple = Seq<'a>;
    type SerializeTupleStruct = Seq<'a>;
    type SerializeTupleVariant = Seq<'a>;
    type SerializeMap = Map<'a>;
    type SerializeStruct = &'a mut Walker;
    type SerializeStructVariant = &'a mut Walker;

    nothing!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_char(char),
        serialize_str(&str),
        serialize_bytes(&[u8]),
        serialize_none(),
        serialize_unit(),
        serialize_unit_struct(&'static str),
        serialize_unit_variant(&'static str, u32, &'static str),
    );

    fn serialize_f32(self, v: f32) -> Result<(), Stop> {
        self.number(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Stop> {
        self.number(v)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Stop> {
        v.serialize(self)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<(), Stop> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), Stop> {
        self.visit(variant.to_string(), v)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Seq<'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Seq<'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Seq<'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Seq<'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Map<'a>, Stop> {
        Ok(Map {
            w: self,
            key: String::new(),
        })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Stop> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, Stop> {
        Ok(self)
    }
}

/// A sequence or tuple: items named `[i]`.
pub(crate) struct Seq<'a> {
    w: &'a mut Walker,
    index: usize,
}

impl Seq<'_> {
    fn item<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        let part = format!("[{}]", self.index);
        self.index += 1;
        self.w.visit(part, v)
    }
}

macro_rules! seq_like {
    ($($trait:ident: $method:ident),*) => {$(
        impl ser::$trait for Seq<'_> {
            type Ok = ();
            type Error = Stop;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
                self.item(v)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        }
    )*};
}

seq_like!(
    SerializeSeq: serialize_element,
    SerializeTuple: serialize_element,
    SerializeTupleStruct: serialize_field,
    SerializeTupleVariant: serialize_field
);

/// A map: values named by their key's text.
pub(crate) struct Map<'a> {
    w: &'a mut Walker,
    key: String,
}

impl ser::SerializeMap for Map<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Stop> {
        self.key = serde_json::to_string(key)
            .map(|k| k.trim_matches('"').to_string())
            .unwrap_or_default();
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        let key = std::mem::take(&mut self.key);
        self.w.visit(key, v)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

macro_rules! struct_like {
    ($($trait:ident),*) => {$(
        impl ser::$trait for &mut Walker {
            type Ok = ();
            type Error = Stop;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                v: &T,
            ) -> Result<(), Stop> {
                self.visit(key.to_string(), v)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        }
    )*};
}

struct_like!(SerializeStruct, SerializeStructVariant);

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Inner {
        a: f64,
        b: Option<f64>,
    }

    #[derive(serde::Serialize)]
    struct Outer {
        name: &'static str,
        #[serde(flatten)]
        top: Inner,
        rows: Vec<Inner>,
    }

    #[test]
    fn finds_the_first_non_finite_number_with_its_path() {
        let ok = Inner { a: 1.0, b: None };
        assert!(first_non_finite(&ok).is_none());
        let v = Outer {
            name: "x",
            top: Inner {
                a: 2.0,
                b: Some(3.0),
            },
            rows: vec![
                Inner { a: 1.0, b: None },
                Inner {
                    a: 0.5,
                    b: Some(f64::NEG_INFINITY),
                },
            ],
        };
        let f = first_non_finite(&v).unwrap();
        assert_eq!(f.path, "rows[1].b");
        assert_eq!(f.value, f64::NEG_INFINITY);
        let flat = Outer {
            name: "x",
            top: Inner {
                a: f64::NAN,
                b: None,
            },
            rows: vec![],
        };
        assert_eq!(first_non_finite(&flat).unwrap().path, "a");
        assert_eq!(first_non_finite(&[1.0f32, f32::NAN]).unwrap().path, "[1]");
    }
}
