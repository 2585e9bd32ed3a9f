//! A TF buffer (the role of tf2's `BufferCore`): the frame tree of static and timed
//! edges, composed through any chain (map → odom → base_link), looked up at a time.
//!
//! Storage, chaining and interpolation are the `transforms` crate's `Registry` (MIT,
//! no_std, no unsafe, no middleware). This wrapper adds what a ROS node needs on top:
//! frame names without a leading `/`, seconds as ROS stamps give them, a look-up at a time
//! that may use the newest sample when the time is at most `tolerance` past it, the
//! freshness check of tf2's `transform_tolerance`, and errors as one enum. No ROS types:
//! the node's adapter turns `tf2_msgs/TFMessage` into [`Edge`]s.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use std::time::Duration;
use transforms::Registry;
use transforms::errors::RegistryError;
use transforms::geometry as g;
use transforms::time::{Stamp, Timestamp};

/// One edge: where `child` is in `parent` at `stamp_s` (s; ignored for a static edge).
#[derive(Debug, Clone, PartialEq)]
pub struct Edge {
    pub parent: String,
    pub child: String,
    pub translation: [f64; 3],
    /// Quaternion x, y, z, w (as in geometry_msgs); normalised on insertion.
    pub rotation: [f64; 4],
    pub stamp_s: f64,
}

/// A transform found, and the time it holds at (None: all edges static).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Found {
    /// Maps coordinates in the source frame to the target frame.
    pub transform: Isometry3<f64>,
    pub stamp_s: Option<f64>,
}

impl Found {
    /// A point of the source frame's plane z = 0, in the target frame (x, y).
    pub fn apply_xy(&self, x: f64, y: f64) -> (f64, f64) {
        let p = self.transform * nalgebra::Point3::new(x, y, 0.0);
        (p.x, p.y)
    }

    /// Rotation about z of the source frame in the target frame (rad).
    pub fn yaw(&self) -> f64 {
        self.transform.rotation.euler_angles().2
    }
}

/// Why a transform could not be had (or stored).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TfError {
    #[error("frame `{0}` is unknown to TF")]
    UnknownFrame(String),
    #[error("no TF chain connects `{target}` and `{source_frame}`")]
    NoPath {
        target: String,
        source_frame: String,
    },
    #[error(
        "TF `{target}` <- `{source_frame}` at {requested:.3} s: not covered (newest common {newest:?} s)"
    )]
    Extrapolation {
        target: String,
        source_frame: String,
        requested: f64,
        newest: Option<f64>,
    },
    #[error(
        "TF `{target}` <- `{source_frame}` is stale: {age:.3} s old (transform_tolerance {tolerance} s)"
    )]
    Stale {
        target: String,
        source_frame: String,
        age: f64,
        tolerance: f64,
    },
    #[error("bad TF edge `{parent}` -> `{child}`: {reason}")]
    BadEdge {
        parent: String,
        child: String,
        reason: String,
    },
}

impl TfError {
    /// A look-up at a time newer than the data (waiting may help, as tf2's message
    /// filter waits).
    pub fn is_future(&self) -> bool {
        matches!(self, TfError::Extrapolation { requested, newest: Some(n), .. } if requested > n)
    }
}

/// A frame name as TF keys it: without a leading `/`.
pub fn frame_name(s: &str) -> &str {
    s.trim_start_matches('/')
}

fn nanos(t: f64) -> Timestamp {
    // Negative and non-finite stamps are refused before (BadEdge); saturate anyway.
    Timestamp::from_nanos(if t.is_finite() && t > 0.0 {
        (t * 1e9).round().min(u64::MAX as f64) as u64
    } else {
        0
    })
}

fn secs(t: Timestamp) -> f64 {
    t.as_seconds_lossy()
}

/// The buffer. Timed edges older than `cache` behind their child's newest are dropped.
#[derive(Debug)]
pub struct TfBuffer {
    registry: Registry,
}

impl TfBuffer {
    /// tf2's default cache: 10 s.
    pub const DEFAULT_CACHE: Duration = Duration::from_secs(10);

    pub fn new(cache: Duration) -> TfBuffer {
        TfBuffer {
            registry: Registry::with_max_age(cache),
        }
    }

    /// Stores an edge (static: valid at all times). A child's parent is its first one.
    pub fn insert(&mut self, e: &Edge, is_static: bool) -> Result<(), TfError> {
        let bad = |reason: String| TfError::BadEdge {
            parent: e.parent.clone(),
            child: e.child.clone(),
            reason,
        };
        let (parent, child) = (frame_name(&e.parent), frame_name(&e.child));
        if parent.is_empty() || child.is_empty() {
            return Err(bad("empty frame name".into()));
        }
        let good_stamp = e.stamp_s.is_finite() && e.stamp_s > 0.0;
        if !is_static && !good_stamp {
            return Err(bad(format!("stamp {} s", e.stamp_s)));
        }
        let [x, y, z, w] = e.rotation;
        let q = g::Quaternion { w, x, y, z }
            .normalize()
            .map_err(|err| bad(err.to_string()))?;
        let [tx, ty, tz] = e.translation;
        let stamp = if is_static {
            Stamp::Static
        } else {
            Stamp::At(nanos(e.stamp_s))
        };
        let t = g::Transform::new(parent, child, g::Vector3::new(tx, ty, tz), q, stamp)
            .map_err(|err| bad(err.to_string()))?;
        self.registry
            .add_transform(t)
            .map_err(|err| bad(err.to_string()))
    }

    /// `source` in `target` at the newest time all edges of the chain cover.
    pub fn latest(&self, target: &str, source: &str) -> Result<Found, TfError> {
        let (t, s) = (frame_name(target), frame_name(source));
        match self
            .registry
            .latest_common_time(t, s)
            .map_err(|e| self.error(t, s, None, e))?
        {
            Stamp::Static => self.exact(t, s, Timestamp::from_nanos(0), None),
            Stamp::At(at) => self.exact(t, s, at, Some(secs(at))),
        }
    }

    /// [`latest`](Self::latest), refused as stale when older than `tolerance` at `now`.
    pub fn latest_fresh(
        &self,
        target: &str,
        source: &str,
        now: f64,
        tolerance: f64,
    ) -> Result<Found, TfError> {
        let f = self.latest(target, source)?;
        match f.stamp_s {
            Some(at) if now - at > tolerance => Err(TfError::Stale {
                target: frame_name(target).into(),
                source_frame: frame_name(source).into(),
                age: now - at,
                tolerance,
            }),
            _ => Ok(f),
        }
    }

    /// `source` in `target` at `at` (s), interpolated between samples; a time at most
    /// `tolerance` past the newest common one gets the newest.
    pub fn at(
        &self,
        target: &str,
        source: &str,
        at: f64,
        tolerance: f64,
    ) -> Result<Found, TfError> {
        let (t, s) = (frame_name(target), frame_name(source));
        match self.exact(t, s, nanos(at), Some(at)) {
            Err(e @ TfError::Extrapolation { .. }) => match e {
                TfError::Extrapolation {
                    newest: Some(n), ..
                } if at > n && at - n <= tolerance => self.latest(t, s),
                other => Err(other),
            },
            r => r,
        }
    }

    fn exact(&self, t: &str, s: &str, at: Timestamp, at_s: Option<f64>) -> Result<Found, TfError> {
        let tr = self
            .registry
            .get_transform(t, s, at)
            .map_err(|e| self.error(t, s, at_s, e))?;
        let v = tr.translation();
        let q = tr.rotation();
        let rotation = UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.x, q.y, q.z));
        Ok(Found {
            transform: Isometry3::from_parts(
                Translation3::from(Vector3::new(v.x, v.y, v.z)),
                rotation,
            ),
            stamp_s: at_s,
        })
    }

    fn error(&self, t: &str, s: &str, requested: Option<f64>, e: RegistryError) -> TfError {
        let newest = || match self.registry.latest_common_time(t, s) {
            Ok(Stamp::At(n)) => Some(secs(n)),
            _ => None,
        };
        match e {
            RegistryError::UnknownFrame(f) => TfError::UnknownFrame(f),
            RegistryError::Disconnected { .. } => TfError::NoPath {
                target: t.into(),
                source_frame: s.into(),
            },
            _ => TfError::Extrapolation {
                target: t.into(),
                source_frame: s.into(),
                requested: requested.unwrap_or(f64::NAN),
                newest: newest(),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn edge(parent: &str, child: &str, x: f64, y: f64, yaw: f64, t: f64) -> Edge {
        let (s, c) = (0.5 * yaw).sin_cos();
        Edge {
            parent: parent.into(),
            child: child.into(),
            translation: [x, y, 0.0],
            rotation: [0.0, 0.0, s, c],
            stamp_s: t,
        }
    }

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9
    }

    #[test]
    fn a_chain_composes_static_and_timed_edges_by_hand() {
        let mut tf = TfBuffer::new(TfBuffer::DEFAULT_CACHE);
        // map -> odom: odom's origin at (1, 2), turned 90°.
        tf.insert(&edge("/map", "odom", 1.0, 2.0, FRAC_PI_2, 0.0), true)
            .unwrap();
        // odom -> base_link at t = 10 and 11: (1, 0) then (3, 0), facing +x of odom.
        tf.insert(&edge("odom", "base_link", 1.0, 0.0, 0.0, 10.0), false)
            .unwrap();
        tf.insert(&edge("odom", "base_link", 3.0, 0.0, 0.0, 11.0), false)
            .unwrap();
        // base_link -> laser: 0.5 ahead, mounted backwards.
        tf.insert(
            &edge("base_link", "laser", 0.5, 0.0, std::f64::consts::PI, 0.0),
            true,
        )
        .unwrap();
        // Newest: base at odom (3, 0) = map (1, 2) + R90 (3, 0) = (1, 5), yaw 90°.
        let f = tf.latest("map", "/base_link").unwrap();
        assert_eq!(f.stamp_s, Some(11.0));
        assert!(close(f.apply_xy(0.0, 0.0), (1.0, 5.0)));
        assert!((f.yaw() - FRAC_PI_2).abs() < 1e-9);
        // Halfway in time: interpolated odom (2, 0) -> map (1, 4).
        let h = tf.at("map", "base_link", 10.5, 0.0).unwrap();
        assert!(close(h.apply_xy(0.0, 0.0), (1.0, 4.0)));
        // A laser point 1 m ahead of the (backwards) laser: 0.5 behind the base, so
        // odom (2.5, 0) at t = 11, map (1, 4.5).
        let l = tf.at("map", "laser", 11.0, 0.0).unwrap();
        assert!(
            close(l.apply_xy(1.0, 0.0), (1.0, 4.5)),
            "{:?}",
            l.apply_xy(1.0, 0.0)
        );
        // The inverse direction.
        let inv = tf.latest("base_link", "map").unwrap();
        assert!(close(inv.apply_xy(1.0, 5.0), (0.0, 0.0)));
    }

    #[test]
    fn errors_name_what_is_missing() {
        let mut tf = TfBuffer::new(TfBuffer::DEFAULT_CACHE);
        tf.insert(&edge("map", "odom", 0.0, 0.0, 0.0, 0.0), true)
            .unwrap();
        tf.insert(&edge("odom", "base_link", 1.0, 0.0, 0.0, 10.0), false)
            .unwrap();
        tf.insert(&edge("odom", "base_link", 2.0, 0.0, 0.0, 11.0), false)
            .unwrap();
        tf.insert(&edge("world", "other", 0.0, 0.0, 0.0, 0.0), true)
            .unwrap();
        assert_eq!(
            tf.latest("map", "nowhere"),
            Err(TfError::UnknownFrame("nowhere".into()))
        );
        assert!(matches!(
            tf.latest("map", "other"),
            Err(TfError::NoPath { .. })
        ));
        // Past the newest: within tolerance the newest, beyond it an error that says future.
        let f = tf.at("map", "base_link", 11.05, 0.1).unwrap();
        assert!(close(f.apply_xy(0.0, 0.0), (2.0, 0.0)));
        let e = tf.at("map", "base_link", 11.5, 0.1).unwrap_err();
        assert!(e.is_future(), "{e}");
        let e = tf.at("map", "base_link", 9.0, 0.1).unwrap_err();
        assert!(
            matches!(e, TfError::Extrapolation { .. }) && !e.is_future(),
            "{e}"
        );
        // Freshness against a clock.
        assert!(tf.latest_fresh("map", "base_link", 11.2, 0.5).is_ok());
        assert!(matches!(
            tf.latest_fresh("map", "base_link", 12.0, 0.5),
            Err(TfError::Stale { .. })
        ));
        // Bad edges are refused, the buffer unchanged.
        let mut nan = edge("odom", "base_link", f64::NAN, 0.0, 0.0, 12.0);
        assert!(matches!(
            tf.insert(&nan, false),
            Err(TfError::BadEdge { .. })
        ));
        nan.translation[0] = 0.0;
        nan.rotation = [0.0; 4];
        assert!(matches!(
            tf.insert(&nan, false),
            Err(TfError::BadEdge { .. })
        ));
        assert_eq!(tf.latest("map", "base_link").unwrap().stamp_s, Some(11.0));
    }

    #[test]
    fn an_all_static_chain_holds_at_any_time() {
        let mut tf = TfBuffer::new(TfBuffer::DEFAULT_CACHE);
        tf.insert(&edge("map", "odom", 1.0, 0.0, 0.0, 0.0), true)
            .unwrap();
        let f = tf.latest("map", "odom").unwrap();
        assert_eq!(f.stamp_s, None);
        assert!(tf.latest_fresh("map", "odom", 1e9, 0.1).is_ok());
        assert!(close(
            tf.at("map", "odom", 123.0, 0.0).unwrap().apply_xy(0.0, 0.0),
            (1.0, 0.0)
        ));
    }
}
