//! A parameter value as ROS 2 types it, shared by `--ros-args` (`-p name:=value`), the
//! node's parameters and its bag log, and its conversions to and from ros2-client's.

use ros2_client::parameters::{self as rparams, ParameterType, raw};

/// A parameter value as ROS 2 types it (rcl_interfaces/msg/ParameterValue).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Bool(bool),
    Integer(i64),
    Double(f64),
    String(String),
    DoubleArray(Vec<f64>),
}

impl ParamValue {
    /// rcl_interfaces/msg/ParameterType of this value.
    pub fn type_id(&self) -> u8 {
        match self {
            ParamValue::Bool(_) => 1,
            ParamValue::Integer(_) => 2,
            ParamValue::Double(_) => 3,
            ParamValue::String(_) => 4,
            ParamValue::DoubleArray(_) => 8,
        }
    }

    pub(crate) fn type_name(&self) -> &'static str {
        match self {
            ParamValue::Bool(_) => "bool",
            ParamValue::Integer(_) => "integer",
            ParamValue::Double(_) => "double",
            ParamValue::String(_) => "string",
            ParamValue::DoubleArray(_) => "double array",
        }
    }

    /// From a YAML value (params file, or `-p name:=value` read as YAML like ROS does).
    pub fn from_yaml(v: &serde_yaml::Value) -> Result<ParamValue, String> {
        use serde_yaml::Value as Y;
        match v {
            Y::Bool(b) => Ok(ParamValue::Bool(*b)),
            Y::Number(n) => {
                if let Some(i) = n.as_i64() {
                    Ok(ParamValue::Integer(i))
                } else if let Some(f) = n.as_f64() {
                    Ok(ParamValue::Double(f))
                } else {
                    Err(format!("number {n} is out of range"))
                }
            }
            Y::String(s) => Ok(ParamValue::String(s.clone())),
            Y::Sequence(items) => items
                .iter()
                .map(|i| match i {
                    Y::Number(n) => n.as_f64().ok_or_else(|| format!("bad number {n}")),
                    other => Err(format!("array items must be numbers, got {other:?}")),
                })
                .collect::<Result<Vec<f64>, String>>()
                .map(ParamValue::DoubleArray),
            Y::Null => Ok(ParamValue::String(String::new())),
            other => Err(format!("unsupported parameter value {other:?}")),
        }
    }

    /// Parses the text of `-p name:=value`.
    pub fn from_arg(text: &str) -> Result<ParamValue, String> {
        let v: serde_yaml::Value =
            serde_yaml::from_str(text).map_err(|e| format!("cannot read `{text}`: {e}"))?;
        ParamValue::from_yaml(&v)
    }
}

/// A parameter value from the wire.
pub fn from_raw(v: &raw::ParameterValue) -> Result<ParamValue, String> {
    Ok(match rparams::ParameterValue::from(v.clone()) {
        rparams::ParameterValue::Boolean(b) => ParamValue::Bool(b),
        rparams::ParameterValue::Integer(i) => ParamValue::Integer(i),
        rparams::ParameterValue::Double(d) => ParamValue::Double(d),
        rparams::ParameterValue::String(s) => ParamValue::String(s),
        rparams::ParameterValue::DoubleArray(a) => ParamValue::DoubleArray(a),
        rparams::ParameterValue::IntegerArray(a) => {
            ParamValue::DoubleArray(a.into_iter().map(|i| i as f64).collect())
        }
        rparams::ParameterValue::NotSet => return Err("cannot unset a parameter".into()),
        other => {
            return Err(format!(
                "unsupported parameter type {:?}",
                other.to_parameter_type()
            ));
        }
    })
}

/// A parameter value for the wire.
pub fn to_raw(v: &ParamValue) -> raw::ParameterValue {
    let r = match v {
        ParamValue::Bool(b) => rparams::ParameterValue::Boolean(*b),
        ParamValue::Integer(i) => rparams::ParameterValue::Integer(*i),
        ParamValue::Double(d) => rparams::ParameterValue::Double(*d),
        ParamValue::String(s) => rparams::ParameterValue::String(s.clone()),
        ParamValue::DoubleArray(a) => rparams::ParameterValue::DoubleArray(a.clone()),
    };
    r.into()
}

pub fn param_type(v: &ParamValue) -> ParameterType {
    match v {
        ParamValue::Bool(_) => ParameterType::Bool,
        ParamValue::Integer(_) => ParameterType::Integer,
        ParamValue::Double(_) => ParameterType::Double,
        ParamValue::String(_) => ParameterType::String,
        ParamValue::DoubleArray(_) => ParameterType::DoubleArray,
    }
}
