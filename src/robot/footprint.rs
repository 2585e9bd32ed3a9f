//! The robot's footprint as Nav2 gives it: a polygon in the robot's frame, written
//! `"[[x, y], [x, y], ...]"` (m). The node uses it through its circumscribed radius (the
//! farthest corner from the robot's origin): a round body that contains the polygon, so
//! that every obstacle grown by it keeps the footprint clear whatever the heading.

use crate::world::geometry::{Point, cross};
use crate::world::segment::closest_points;

/// A simple polygon of at least three corners (m, robot frame).
#[derive(Debug, Clone, PartialEq)]
pub struct Footprint {
    pub corners: Vec<Point>,
}

/// Why a footprint string is not a polygon.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FootprintError {
    #[error("not of the form [[x, y], [x, y], ...]: {0}")]
    Syntax(String),
    #[error("a polygon needs at least 3 corners, got {0}")]
    TooFewCorners(usize),
    #[error("corner {0} is not finite")]
    NotFinite(usize),
    #[error("the corners enclose no area (all on one line)")]
    NoArea,
    #[error("edges {0} and {1} cross: not a simple polygon")]
    Crossing(usize, usize),
}

impl Footprint {
    /// Parses Nav2's string form; `"[]"` or an empty string is no footprint (None).
    pub fn parse(text: &str) -> Result<Option<Footprint>, FootprintError> {
        let t = text.trim();
        if t.is_empty() || t.replace(' ', "") == "[]" {
            return Ok(None);
        }
        let pairs: Vec<Vec<f64>> =
            serde_yaml::from_str(t).map_err(|e| FootprintError::Syntax(e.to_string()))?;
        let corners = (pairs.iter().enumerate())
            .map(|(i, xy)| match xy.as_slice() {
                [x, y] if x.is_finite() && y.is_finite() => Ok(Point::new(*x, *y)),
                [_, _] => Err(FootprintError::NotFinite(i)),
                _ => Err(FootprintError::Syntax(format!(
                    "corner {i} has {} numbers, not 2",
                    xy.len()
                ))),
            })
            .collect::<Result<Vec<Point>, _>>()?;
        let f = Footprint { corners };
        f.check()?;
        Ok(Some(f))
    }

    fn check(&self) -> Result<(), FootprintError> {
        let n = self.corners.len();
        if n < 3 {
            return Err(FootprintError::TooFewCorners(n));
        }
        if self.area().abs() < 1e-12 {
            return Err(FootprintError::NoArea);
        }
        let edge = |i: usize| (self.corners[i], self.corners[(i + 1) % n]);
        for i in 0..n {
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue; // neighbours across the closing corner
                }
                let ((a, b), (c, d)) = (edge(i), edge(j));
                if closest_points(a, b, c, d).2 == 0.0 {
                    return Err(FootprintError::Crossing(i, j));
                }
            }
        }
        Ok(())
    }

    /// The signed area (shoelace formula).
    pub fn area(&self) -> f64 {
        let n = self.corners.len();
        let sum: f64 = (0..n)
            .map(|i| cross(self.corners[i], self.corners[(i + 1) % n]))
            .sum();
        0.5 * sum
    }

    /// The farthest corner's distance from the robot's origin (m).
    pub fn circumscribed_radius(&self) -> f64 {
        self.corners.iter().map(|c| c.norm()).fold(0.0, f64::max)
    }

    /// Nav2's string form.
    pub fn to_nav2_string(&self) -> String {
        let corners: Vec<String> = (self.corners.iter())
            .map(|c| format!("[{}, {}]", c.x, c.y))
            .collect();
        format!("[{}]", corners.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rectangle_is_read_and_its_circumscribed_radius_is_its_far_corner() {
        let f = Footprint::parse("[[0.3, 0.2], [0.3, -0.2], [-0.1, -0.2], [-0.1, 0.2]]")
            .unwrap()
            .unwrap();
        assert_eq!(f.corners.len(), 4);
        assert!((f.circumscribed_radius() - 0.13f64.sqrt()).abs() < 1e-12);
        assert!((f.area().abs() - 0.16).abs() < 1e-12);
        let again = Footprint::parse(&f.to_nav2_string()).unwrap().unwrap();
        assert_eq!(again, f);
        assert_eq!(Footprint::parse("[]"), Ok(None));
        assert_eq!(Footprint::parse(""), Ok(None));
    }

    #[test]
    fn what_is_not_a_polygon_is_refused_with_the_reason() {
        let e = |s: &str| Footprint::parse(s).unwrap_err();
        assert_eq!(e("[[0, 0], [1, 0]]"), FootprintError::TooFewCorners(2));
        assert_eq!(e("[[0, 0], [1, 0], [2, 0]]"), FootprintError::NoArea);
        assert!(matches!(
            e("[[0, 0], [1, 0, 3], [2, 1]]"),
            FootprintError::Syntax(_)
        ));
        assert!(matches!(e("0.2"), FootprintError::Syntax(_)));
        assert!(matches!(
            e("[[0, 0], [1, .nan], [2, 1]]"),
            FootprintError::NotFinite(1)
        ));
        // A bow tie: edges 0 and 2 cross.
        assert_eq!(
            e("[[0, 0], [2, 2], [2, 0], [0, 1]]"),
            FootprintError::Crossing(0, 2)
        );
    }
}
