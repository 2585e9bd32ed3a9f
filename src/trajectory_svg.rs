//! SVG figures of robot trajectories in a workspace, as the demo draws them: the room, the
//! obstacles (where they started, and where they ended when they moved, Fig. 14), the goal
//! (a green square, as in the paper's figures; white where a moving goal ended), the planner's waypoints, and one polyline per path
//! coloured by its outcome. Pure: the text is returned; the caller writes it.

use crate::geometry::{Circle, Point, Room};
use crate::simulator::Outcome;
use std::fmt::Write;

/// Pixels per workspace unit.
const SCALE: f64 = 48.0;
/// Margin around the room (px); the legend goes below.
const MARGIN: f64 = 24.0;
const LEGEND: f64 = 44.0;

/// One path of a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct FigurePath {
    pub points: Vec<Point>,
    pub outcome: Outcome,
    /// The attempted step that collided, drawn dashed.
    pub collision_at: Option<Point>,
    /// Planner waypoints of this path (drawn as small diamonds).
    pub waypoints: Vec<Point>,
}

/// A figure: one workspace, many paths.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    pub title: String,
    pub room: Room,
    pub obstacles: Vec<Circle>,
    /// Where moving obstacles ended (empty for static ones).
    pub obstacles_end: Vec<Circle>,
    pub goal: Point,
    /// Where a moving goal ended (one per path).
    pub goal_ends: Vec<Point>,
    pub paths: Vec<FigurePath>,
}

fn colour(o: Outcome) -> &'static str {
    match o {
        Outcome::Goal => "#1f77b4",
        Outcome::Collision => "#d62728",
        Outcome::Timeout => "#ff7f0e",
    }
}

impl Figure {
    fn x(&self, x: f64) -> f64 {
        MARGIN + (x - self.room.x0) * SCALE
    }
    fn y(&self, y: f64) -> f64 {
        MARGIN + (self.room.y1 - y) * SCALE
    }

    /// The figure as a standalone SVG document.
    pub fn to_svg(&self) -> String {
        let (w, h) = self.room.size();
        let width = 2.0 * MARGIN + w * SCALE;
        let height = 2.0 * MARGIN + h * SCALE + LEGEND;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(s, "<title>{}</title>", escape(&self.title));
        let _ = writeln!(
            s,
            r##"<rect x="0" y="0" width="{width:.0}" height="{height:.0}" fill="#ffffff"/>"##
        );
        let _ = writeln!(
            s,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#000000" stroke-width="2"/>"##,
            self.x(self.room.x0),
            self.y(self.room.y1),
            w * SCALE,
            h * SCALE
        );
        for o in &self.obstacles_end {
            let _ = writeln!(
                s,
                r##"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" fill="none" stroke="#888888" stroke-dasharray="4 3"/>"##,
                self.x(o.center.x),
                self.y(o.center.y),
                o.radius * SCALE
            );
        }
        for o in &self.obstacles {
            let _ = writeln!(
                s,
                r##"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" fill="#bbbbbb" stroke="#666666"/>"##,
                self.x(o.center.x),
                self.y(o.center.y),
                o.radius * SCALE
            );
        }
        let square = |s: &mut String, p: Point, fill: &str| {
            let _ = writeln!(
                s,
                r##"<rect x="{:.1}" y="{:.1}" width="10" height="10" fill="{fill}" stroke="#000000"/>"##,
                self.x(p.x) - 5.0,
                self.y(p.y) - 5.0
            );
        };
        for g in &self.goal_ends {
            square(&mut s, *g, "#ffffff");
        }
        for p in &self.paths {
            for q in &p.waypoints {
                let (cx, cy) = (self.x(q.x), self.y(q.y));
                let _ = writeln!(
                    s,
                    r##"<path d="M{:.1},{:.1} l4,4 l-4,4 l-4,-4 z" fill="#9467bd"/>"##,
                    cx,
                    cy - 4.0
                );
            }
        }
        for p in &self.paths {
            let c = colour(p.outcome);
            let pts: Vec<String> = p
                .points
                .iter()
                .map(|q| format!("{:.1},{:.1}", self.x(q.x), self.y(q.y)))
                .collect();
            let _ = writeln!(
                s,
                r#"<polyline points="{}" fill="none" stroke="{c}" stroke-width="1.5"/>"#,
                pts.join(" ")
            );
            for q in &p.points {
                let _ = writeln!(
                    s,
                    r#"<circle cx="{:.1}" cy="{:.1}" r="1.8" fill="{c}"/>"#,
                    self.x(q.x),
                    self.y(q.y)
                );
            }
            if let Some(first) = p.points.first() {
                let (cx, cy) = (self.x(first.x), self.y(first.y));
                let _ = writeln!(
                    s,
                    r##"<path d="M{:.1},{:.1} l5,9 l-10,0 z" fill="#222222"/>"##,
                    cx,
                    cy - 6.0
                );
            }
            if let (Some(last), Some(hit)) = (p.points.last(), p.collision_at) {
                let _ = writeln!(
                    s,
                    r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{c}" stroke-dasharray="3 2"/>"#,
                    self.x(last.x),
                    self.y(last.y),
                    self.x(hit.x),
                    self.y(hit.y)
                );
            }
        }
        square(&mut s, self.goal, "#2ca02c");
        // Legend.
        let ly = height - LEGEND + 14.0;
        let _ = writeln!(
            s,
            r#"<text x="{MARGIN}" y="{ly:.0}">{}</text>"#,
            escape(&self.title)
        );
        let mut x = MARGIN;
        for (label, c) in [
            ("goal reached", colour(Outcome::Goal)),
            ("collision", colour(Outcome::Collision)),
            ("timeout", colour(Outcome::Timeout)),
        ] {
            let _ = writeln!(
                s,
                r#"<line x1="{x:.0}" y1="{:.0}" x2="{:.0}" y2="{:.0}" stroke="{c}" stroke-width="3"/><text x="{:.0}" y="{:.0}">{label}</text>"#,
                ly + 16.0,
                x + 18.0,
                ly + 16.0,
                x + 22.0,
                ly + 20.0
            );
            x += 110.0;
        }
        let _ = writeln!(
            s,
            r##"<rect x="{x:.0}" y="{:.0}" width="10" height="10" fill="#2ca02c" stroke="#000000"/><text x="{:.0}" y="{:.0}">goal</text>"##,
            ly + 11.0,
            x + 14.0,
            ly + 20.0
        );
        s.push_str("</svg>\n");
        s
    }
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_figure_places_room_obstacles_goal_and_paths_in_svg_coordinates() {
        let f = Figure {
            title: "a <test>".into(),
            room: Room::PAPER,
            obstacles: vec![Circle::new(3.0, 6.0, 0.75)],
            obstacles_end: vec![],
            goal: Point::new(8.0, 8.0),
            goal_ends: vec![],
            paths: vec![FigurePath {
                points: vec![Point::new(0.0, 0.0), Point::new(10.0, 10.0)],
                outcome: Outcome::Collision,
                collision_at: Some(Point::new(10.0, 11.0)),
                waypoints: vec![],
            }],
        };
        let s = f.to_svg();
        assert!(s.starts_with("<svg") && s.ends_with("</svg>\n"));
        assert!(s.contains("<title>a &lt;test&gt;</title>"));
        // Obstacle (3, 6): x = 24 + 3·48, y = 24 + (10 − 6)·48; radius 0.75·48.
        assert!(s.contains(r#"cx="168.0" cy="216.0" r="36.0""#), "{s}");
        // The path from (0, 0) (bottom left) to (10, 10) (top right), y flipped.
        assert!(s.contains(r#"points="24.0,504.0 504.0,24.0""#), "{s}");
        assert!(s.contains("#d62728"), "collision colour");
        // The goal square centred at (8, 8).
        assert!(s.contains(r#"x="403.0" y="115.0" width="10""#), "{s}");
        // The attempted step, dashed.
        assert!(s.contains(r#"x2="504.0" y2="-24.0""#), "{s}");
    }
}
