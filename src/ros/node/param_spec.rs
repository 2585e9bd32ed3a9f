//! One declared parameter ([`ParamSpec`]): its name, type, accepted values ([`Rule`]),
//! read-only flag, description and where its value lives in the parameter struct. The
//! declaration alone drives reading, setting and validating the value, the rcl_interfaces
//! `ParameterDescriptor` (with its numeric range) and the documentation's table.

use crate::pathfinder::version::Version;
use crate::robot::footprint::Footprint;
use crate::ros::wire::param_value::{ParamValue, param_type};
use crate::world::geometry::Room;
use ros2_client::parameters::{NumericRange, ParameterDescriptor};
use std::path::PathBuf;

/// Why a parameter was not set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("no parameter `{0}`")]
    Unknown(String),
    #[error("parameter `{0}` is read-only")]
    ReadOnly(String),
    #[error("parameter `{name}` is {expected}, got {got}")]
    WrongType {
        name: String,
        expected: &'static str,
        got: &'static str,
    },
    #[error("parameter `{name}`: {reason}")]
    Invalid { name: String, reason: String },
}

/// One end of an [`Interval`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    Unbounded,
    /// The end itself excluded.
    Open(f64),
    /// The end itself included.
    Closed(f64),
}

/// The finite doubles a parameter accepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    pub lo: Bound,
    pub hi: Bound,
}

/// The values a parameter accepts, beyond what its type allows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    /// Whatever the type allows.
    Any,
    /// A string that is not empty.
    NonEmpty,
    /// A frame name: a leading `/` dropped, then not empty.
    Frame,
    /// A finite double in the interval.
    Real(Interval),
    /// An integer of at least this.
    AtLeast(i64),
    /// An integer from the first to the second, both included.
    IntIn(i64, i64),
}

impl Rule {
    /// A finite double > 0.
    pub const POSITIVE: Rule = Rule::Real(Interval {
        lo: Bound::Open(0.0),
        hi: Bound::Unbounded,
    });
    /// A finite double >= 0.
    pub const NON_NEGATIVE: Rule = Rule::Real(Interval {
        lo: Bound::Closed(0.0),
        hi: Bound::Unbounded,
    });

    /// The rule as `describe` and the docs state it (`> 0, <= 1000`).
    fn text(&self) -> String {
        match self {
            Rule::Any => String::new(),
            Rule::NonEmpty | Rule::Frame => "non-empty".into(),
            Rule::Real(i) => i.text(),
            Rule::AtLeast(n) => format!(">= {n}"),
            Rule::IntIn(lo, hi) => format!(">= {lo}, <= {hi}"),
        }
    }

    /// rcl_interfaces' range: inclusive ends, so an open end is the nearest double inside;
    /// a missing end is the largest finite double or integer. Step 0: continuous.
    fn range(&self) -> NumericRange {
        match self {
            Rule::Real(i) => NumericRange::FloatingPointRange {
                from_value: i.lowest(),
                to_value: i.highest(),
                step: 0.0,
            },
            Rule::AtLeast(n) => NumericRange::IntegerRange {
                from_value: *n,
                to_value: i64::MAX,
                step: 1,
            },
            Rule::IntIn(lo, hi) => NumericRange::IntegerRange {
                from_value: *lo,
                to_value: *hi,
                step: 1,
            },
            _ => NumericRange::NotSpecified,
        }
    }
}

impl Interval {
    fn contains(&self, v: f64) -> bool {
        let above = match self.lo {
            Bound::Unbounded => true,
            Bound::Open(lo) => v > lo,
            Bound::Closed(lo) => v >= lo,
        };
        let below = match self.hi {
            Bound::Unbounded => true,
            Bound::Open(hi) => v < hi,
            Bound::Closed(hi) => v <= hi,
        };
        v.is_finite() && above && below
    }

    /// `> 0`, `<= 1000`, or both joined by a comma.
    fn text(&self) -> String {
        let lo = match self.lo {
            Bound::Unbounded => None,
            Bound::Open(x) => Some(format!("> {x}")),
            Bound::Closed(x) => Some(format!(">= {x}")),
        };
        let hi = match self.hi {
            Bound::Unbounded => None,
            Bound::Open(x) => Some(format!("< {x}")),
            Bound::Closed(x) => Some(format!("<= {x}")),
        };
        [lo, hi]
            .into_iter()
            .flatten()
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Why `v` is refused: `must be a finite number > 0` with one end, `must lie in (-1, 1]`
    /// with both.
    fn refusal(&self, v: f64) -> String {
        let (open, a) = match self.lo {
            Bound::Open(a) => ('(', a),
            Bound::Closed(a) => ('[', a),
            Bound::Unbounded => return format!("must be a finite number {}, got {v}", self.text()),
        };
        let (close, b) = match self.hi {
            Bound::Open(b) => (')', b),
            Bound::Closed(b) => (']', b),
            Bound::Unbounded => return format!("must be a finite number {}, got {v}", self.text()),
        };
        format!("must lie in {open}{a}, {b}{close}, got {v}")
    }

    /// The smallest double accepted.
    fn lowest(&self) -> f64 {
        match self.lo {
            Bound::Unbounded => f64::MIN,
            Bound::Open(x) => x.next_up(),
            Bound::Closed(x) => x,
        }
    }

    /// The largest double accepted.
    fn highest(&self) -> f64 {
        match self.hi {
            Bound::Unbounded => f64::MAX,
            Bound::Open(x) => x.next_down(),
            Bound::Closed(x) => x,
        }
    }
}

/// A value given for a parameter, read as the type and rule the parameter wants.
pub struct Given<'a> {
    pub name: &'a str,
    pub value: &'a ParamValue,
}

impl Given<'_> {
    fn wrong(&self, expected: &'static str) -> ParamError {
        ParamError::WrongType {
            name: self.name.into(),
            expected,
            got: self.value.type_name(),
        }
    }

    fn invalid(&self, reason: String) -> ParamError {
        ParamError::Invalid {
            name: self.name.into(),
            reason,
        }
    }

    fn string(&self) -> Result<String, ParamError> {
        match self.value {
            ParamValue::String(s) => Ok(s.clone()),
            _ => Err(self.wrong("string")),
        }
    }

    /// An integer of at least the rule's minimum.
    fn integer(&self, rule: &Rule) -> Result<i64, ParamError> {
        match (self.value, rule) {
            (ParamValue::Integer(i), Rule::AtLeast(n)) if i < n => {
                Err(self.invalid(format!("must be >= {n}, got {i}")))
            }
            (ParamValue::Integer(i), Rule::IntIn(lo, hi)) if i < lo || i > hi => {
                Err(self.invalid(format!("must be >= {lo}, <= {hi}, got {i}")))
            }
            (ParamValue::Integer(i), _) => Ok(*i),
            _ => Err(self.wrong("integer")),
        }
    }
}

/// A type a parameter's value is stored as in the parameter struct: how it is read out as
/// a [`ParamValue`] and how a given value is checked and read in.
pub trait Slot: Sized {
    /// Its ROS 2 type's name, as errors and the docs call it.
    const TYPE: &'static str;
    fn read(&self) -> ParamValue;
    fn parse(given: &Given, rule: &Rule) -> Result<Self, ParamError>;
    /// What the type itself restricts (`holonomic | differential`), if anything.
    fn shape() -> String {
        String::new()
    }
}

impl Slot for f64 {
    const TYPE: &'static str = "double";
    fn read(&self) -> ParamValue {
        ParamValue::Double(*self)
    }
    /// A double; an integer is taken as one.
    fn parse(g: &Given, rule: &Rule) -> Result<f64, ParamError> {
        let v = match g.value {
            ParamValue::Double(d) => *d,
            ParamValue::Integer(i) => *i as f64,
            _ => return Err(g.wrong("double")),
        };
        match rule {
            Rule::Real(i) if !i.contains(v) => Err(g.invalid(i.refusal(v))),
            _ => Ok(v),
        }
    }
}

impl Slot for bool {
    const TYPE: &'static str = "bool";
    fn read(&self) -> ParamValue {
        ParamValue::Bool(*self)
    }
    fn parse(g: &Given, _: &Rule) -> Result<bool, ParamError> {
        match g.value {
            ParamValue::Bool(b) => Ok(*b),
            _ => Err(g.wrong("bool")),
        }
    }
}

impl Slot for String {
    const TYPE: &'static str = "string";
    fn read(&self) -> ParamValue {
        ParamValue::String(self.clone())
    }
    fn parse(g: &Given, rule: &Rule) -> Result<String, ParamError> {
        let s = g.string()?;
        let s = match rule {
            Rule::Frame => s.trim_start_matches('/').to_string(),
            _ => s,
        };
        match rule {
            Rule::Frame | Rule::NonEmpty if s.is_empty() => {
                Err(g.invalid("must not be empty".into()))
            }
            _ => Ok(s),
        }
    }
}

impl Slot for PathBuf {
    const TYPE: &'static str = "string";
    fn read(&self) -> ParamValue {
        ParamValue::String(self.display().to_string())
    }
    fn parse(g: &Given, rule: &Rule) -> Result<PathBuf, ParamError> {
        String::parse(g, rule).map(PathBuf::from)
    }
}

/// A path, or none for an empty string.
impl Slot for Option<PathBuf> {
    const TYPE: &'static str = "string";
    fn read(&self) -> ParamValue {
        let text = self.as_ref().map(|p| p.display().to_string());
        ParamValue::String(text.unwrap_or_default())
    }
    fn parse(g: &Given, _: &Rule) -> Result<Option<PathBuf>, ParamError> {
        let s = g.string()?;
        Ok((!s.is_empty()).then(|| PathBuf::from(s)))
    }
}

/// A learning-rule version (Table 3), or none for an empty string.
impl Slot for Option<Version> {
    const TYPE: &'static str = "string";
    fn read(&self) -> ParamValue {
        ParamValue::String(self.map(|v| v.to_string()).unwrap_or_default())
    }
    fn parse(g: &Given, _: &Rule) -> Result<Option<Version>, ParamError> {
        let s = g.string()?;
        if s.trim().is_empty() {
            return Ok(None);
        }
        s.parse::<Version>()
            .map(Some)
            .map_err(|e| g.invalid(e.to_string()))
    }
    fn shape() -> String {
        "B,E with B, E in 1..=5, or empty".into()
    }
}

impl Slot for u64 {
    const TYPE: &'static str = "integer";
    fn read(&self) -> ParamValue {
        ParamValue::Integer(i64::try_from(*self).unwrap_or(i64::MAX))
    }
    fn parse(g: &Given, rule: &Rule) -> Result<u64, ParamError> {
        let i = g.integer(rule)?;
        u64::try_from(i).map_err(|_| g.invalid(format!("must be >= 0, got {i}")))
    }
}

impl Slot for usize {
    const TYPE: &'static str = "integer";
    fn read(&self) -> ParamValue {
        ParamValue::Integer(i64::try_from(*self).unwrap_or(i64::MAX))
    }
    fn parse(g: &Given, rule: &Rule) -> Result<usize, ParamError> {
        let i = g.integer(rule)?;
        usize::try_from(i).map_err(|_| g.invalid(format!("must fit in usize, got {i}")))
    }
}

/// `[x0, y0, x1, y1]`, finite, with x0 < x1 and y0 < y1; `[]` for no room.
impl Slot for Option<Room> {
    const TYPE: &'static str = "double array";
    fn read(&self) -> ParamValue {
        ParamValue::DoubleArray(self.map_or_else(Vec::new, |r| vec![r.x0, r.y0, r.x1, r.y1]))
    }
    fn parse(g: &Given, _: &Rule) -> Result<Option<Room>, ParamError> {
        let ParamValue::DoubleArray(v) = g.value else {
            return Err(g.wrong("double array"));
        };
        match v.as_slice() {
            [] => Ok(None),
            [x0, y0, x1, y1] if v.iter().all(|x| x.is_finite()) && x0 < x1 && y0 < y1 => {
                Ok(Some(Room {
                    x0: *x0,
                    y0: *y0,
                    x1: *x1,
                    y1: *y1,
                }))
            }
            _ => Err(g.invalid(format!(
                "must be [x0, y0, x1, y1] with x0 < x1, y0 < y1, or [], got {v:?}"
            ))),
        }
    }
    fn shape() -> String {
        "4 finite numbers, x0 < x1, y0 < y1; or []".into()
    }
}

/// Nav2's footprint string `[[x, y], ...]`: a simple polygon; `[]` (or empty) for none.
impl Slot for Option<Footprint> {
    const TYPE: &'static str = "string";
    fn read(&self) -> ParamValue {
        ParamValue::String(
            self.as_ref()
                .map_or_else(|| "[]".into(), Footprint::to_nav2_string),
        )
    }
    fn parse(g: &Given, _: &Rule) -> Result<Option<Footprint>, ParamError> {
        Footprint::parse(&g.string()?).map_err(|e| g.invalid(e.to_string()))
    }
    fn shape() -> String {
        "[[x, y], ...]: 3 or more corners of a simple polygon; or []".into()
    }
}

/// A small integer (an occupancy value).
impl Slot for i8 {
    const TYPE: &'static str = "integer";
    fn read(&self) -> ParamValue {
        ParamValue::Integer(i64::from(*self))
    }
    fn parse(g: &Given, rule: &Rule) -> Result<i8, ParamError> {
        let i = g.integer(rule)?;
        i8::try_from(i).map_err(|_| g.invalid(format!("must be <= 127, got {i}")))
    }
}

/// An enum a parameter names by one of its words (`holonomic`, `differential`).
pub trait Words: Copy + PartialEq + 'static {
    const WORDS: &'static [(&'static str, Self)];
}

impl<T: Words> Slot for T {
    const TYPE: &'static str = "string";
    fn read(&self) -> ParamValue {
        let word = T::WORDS.iter().find(|(_, v)| v == self).map(|(w, _)| *w);
        ParamValue::String(word.unwrap_or_default().into())
    }
    fn parse(g: &Given, _: &Rule) -> Result<T, ParamError> {
        let s = g.string()?;
        match T::WORDS.iter().find(|(w, _)| *w == s) {
            Some((_, v)) => Ok(*v),
            None => Err(g.invalid(format!("must be {}, got `{s}`", either::<T>()))),
        }
    }
    fn shape() -> String {
        let words: Vec<&str> = T::WORDS.iter().map(|(w, _)| *w).collect();
        words.join(" | ")
    }
}

/// `a, b or c`.
fn either<T: Words>() -> String {
    let words: Vec<&str> = T::WORDS.iter().map(|(w, _)| *w).collect();
    match words.split_last() {
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// The type of the value a lens reaches, as a [`ParamSpec`] needs it.
#[derive(Clone, Copy)]
pub struct SlotInfo {
    type_name: &'static str,
    shape: fn() -> String,
}

/// [`SlotInfo`] of the field `lens` reaches (`|p| &p.max_speed`).
pub const fn slot_of<P, T: Slot>(_lens: fn(&P) -> &T) -> SlotInfo {
    SlotInfo {
        type_name: T::TYPE,
        shape: T::shape,
    }
}

/// One declared parameter of the struct `P`.
pub struct ParamSpec<P: 'static> {
    pub name: &'static str,
    pub description: &'static str,
    pub read_only: bool,
    pub rule: Rule,
    /// What the rule and type cannot say (`a readable reflex-nav model file`).
    pub note: &'static str,
    pub slot: SlotInfo,
    /// The value, read from the struct.
    pub get: fn(&P) -> ParamValue,
    /// Checks a value and stores it; on refusal the struct is left as it was.
    pub set: fn(&mut P, &Given, &Rule) -> Result<(), ParamError>,
}

impl<P> ParamSpec<P> {
    /// The value in `p`.
    pub fn read(&self, p: &P) -> ParamValue {
        (self.get)(p)
    }

    /// Checks `value` and stores it in `p` (left alone when refused).
    pub fn write(&self, p: &mut P, value: &ParamValue) -> Result<(), ParamError> {
        let given = Given {
            name: self.name,
            value,
        };
        (self.set)(p, &given, &self.rule)
    }

    /// Its ROS 2 type's name (`double`).
    pub fn type_name(&self) -> &'static str {
        self.slot.type_name
    }

    /// The accepted values in words: rule, type's restriction, note (`> 0; capped by …`).
    pub fn constraints(&self) -> String {
        let parts = [self.rule.text(), (self.slot.shape)(), self.note.to_string()];
        let parts: Vec<String> = parts.into_iter().filter(|s| !s.is_empty()).collect();
        parts.join("; ")
    }

    /// rcl_interfaces' descriptor of the parameter as it is in `p`.
    pub fn descriptor(&self, p: &P) -> ParameterDescriptor {
        ParameterDescriptor {
            name: self.name.into(),
            param_type: param_type(&self.read(p)),
            description: self.description.into(),
            additional_constraints: self.constraints(),
            read_only: self.read_only,
            dynamic_typing: false,
            range: self.rule.range(),
        }
    }
}

/// The parameters as a Markdown table, each with its value in `defaults`.
pub fn markdown_table<P>(specs: &[ParamSpec<P>], defaults: &P) -> String {
    let mut out = String::from(
        "| name | type | default | accepted | read-only | description |\n\
         | --- | --- | --- | --- | --- | --- |\n",
    );
    for s in specs {
        let cells = [
            format!("`{}`", s.name),
            s.type_name().into(),
            format!("`{}`", value_text(&s.read(defaults))),
            s.constraints(),
            if s.read_only { "yes" } else { "" }.into(),
            s.description.into(),
        ];
        let cells: Vec<String> = cells.iter().map(|c| c.replace('|', "\\|")).collect();
        out.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    out
}

/// A value as the docs show it (`0.5`, `map`, `""`, `[0.0, 0.0, 10.0, 10.0]`).
fn value_text(v: &ParamValue) -> String {
    match v {
        ParamValue::Bool(b) => b.to_string(),
        ParamValue::Integer(i) => i.to_string(),
        ParamValue::Double(d) => format!("{d:?}"),
        ParamValue::String(s) if s.is_empty() => "\"\"".into(),
        ParamValue::String(s) => s.clone(),
        ParamValue::DoubleArray(a) => format!("{a:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn given(v: &ParamValue) -> Given<'_> {
        Given {
            name: "x",
            value: v,
        }
    }

    #[test]
    fn intervals_refuse_with_the_rule_and_describe_inclusive_ends() {
        let rate = Rule::Real(Interval {
            lo: Bound::Open(0.0),
            hi: Bound::Closed(1000.0),
        });
        let refusal = |v: f64, r: &Rule| f64::parse(&given(&ParamValue::Double(v)), r);
        assert_eq!(refusal(1000.0, &rate), Ok(1000.0));
        let e = refusal(1000.5, &rate).unwrap_err().to_string();
        assert_eq!(e, "parameter `x`: must lie in (0, 1000], got 1000.5");
        let e = refusal(0.0, &Rule::POSITIVE).unwrap_err().to_string();
        assert_eq!(e, "parameter `x`: must be a finite number > 0, got 0");
        assert!(refusal(f64::INFINITY, &Rule::NON_NEGATIVE).is_err());
        let NumericRange::FloatingPointRange {
            from_value,
            to_value,
            step,
        } = rate.range()
        else {
            panic!("a floating point range")
        };
        assert!(from_value > 0.0 && from_value < 1e-300);
        assert_eq!((to_value, step), (1000.0, 0.0));
        assert_eq!(rate.text(), "> 0, <= 1000");
    }

    #[test]
    fn integers_below_the_minimum_are_refused() {
        let r = Rule::AtLeast(2);
        let e = usize::parse(&given(&ParamValue::Integer(1)), &r).unwrap_err();
        assert_eq!(e.to_string(), "parameter `x`: must be >= 2, got 1");
        assert_eq!(usize::parse(&given(&ParamValue::Integer(2)), &r), Ok(2));
        let e = u64::parse(&given(&ParamValue::Double(2.0)), &r).unwrap_err();
        assert!(matches!(e, ParamError::WrongType { .. }));
    }

    #[test]
    fn integers_outside_a_closed_range_are_refused() {
        let r = Rule::IntIn(0, 200);
        let e = usize::parse(&given(&ParamValue::Integer(201)), &r).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter `x`: must be >= 0, <= 200, got 201"
        );
        let e = usize::parse(&given(&ParamValue::Integer(-1)), &r).unwrap_err();
        assert_eq!(e.to_string(), "parameter `x`: must be >= 0, <= 200, got -1");
        assert_eq!(usize::parse(&given(&ParamValue::Integer(200)), &r), Ok(200));
        assert_eq!(usize::parse(&given(&ParamValue::Integer(0)), &r), Ok(0));
    }
}
