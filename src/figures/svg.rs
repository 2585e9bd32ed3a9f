//! Plain hand-written SVG figures of workspaces (Figs. 6, 8–14 of the paper): the room, the
//! obstacles, the goal (a square), starts (triangles), paths and situation-action arrows.
//! One figure holds one or more panels side by side. No I/O: the text is returned.

use crate::world::geometry::{Circle, Point, Room};
use std::fmt::Write;

/// Colours used across the figures, so that every figure reads the same way.
pub mod colour {
    /// A path that reached the goal.
    pub const GOAL: &str = "#1f77b4";
    /// A path that ended in a collision.
    pub const COLLISION: &str = "#d62728";
    /// A path cut off after the step limit.
    pub const TIMEOUT: &str = "#ff7f0e";
    /// Situation-action arrows.
    pub const ARROW: &str = "#555555";
    /// Second controller (the potential-field baseline).
    pub const BASELINE: &str = "#2ca02c";
    pub const OBSTACLE: &str = "#bbbbbb";
    pub const GOAL_MARK: &str = "#2ca02c";
    pub const START: &str = "#222222";
}

/// What a panel draws, in workspace units.
#[derive(Clone, Debug)]
enum Item {
    Disc {
        c: Point,
        r: f64,
        fill: String,
        stroke: String,
        dashed: bool,
    },
    Square {
        c: Point,
        half: f64,
        fill: String,
    },
    Triangle {
        c: Point,
        size: f64,
        fill: String,
    },
    Line {
        points: Vec<Point>,
        stroke: String,
        width: f64,
        dashed: bool,
    },
    Arrow {
        from: Point,
        to: Point,
        stroke: String,
    },
    Dot {
        c: Point,
        r_px: f64,
        fill: String,
    },
}

/// One panel: a room and what is drawn in it.
#[derive(Clone, Debug)]
pub struct Panel {
    pub title: String,
    pub room: Room,
    items: Vec<Item>,
    notes: Vec<String>,
}

/// A figure: panels in a row and a legend below them.
#[derive(Clone, Debug, Default)]
pub struct Figure {
    pub title: String,
    pub panels: Vec<Panel>,
    pub legend: Vec<(String, String)>,
}

const PANEL_PX: f64 = 360.0;
const MARGIN: f64 = 14.0;
const TITLE_PX: f64 = 22.0;
const NOTE_PX: f64 = 15.0;

impl Panel {
    /// An empty panel of `room`.
    pub fn new(title: impl Into<String>, room: Room) -> Panel {
        Panel {
            title: title.into(),
            room,
            items: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// The room with its obstacles (filled) and goal (square).
    pub fn workspace(
        title: impl Into<String>,
        room: Room,
        obstacles: &[Circle],
        goal: Point,
    ) -> Panel {
        let mut p = Panel::new(title, room);
        for o in obstacles {
            p.obstacle(o, false);
        }
        p.goal(goal);
        p
    }

    /// An obstacle; `dashed` draws an outline only (e.g. where a moving obstacle ended).
    pub fn obstacle(&mut self, o: &Circle, dashed: bool) -> &mut Panel {
        self.items.push(Item::Disc {
            c: o.center,
            r: o.radius,
            fill: if dashed {
                "none".into()
            } else {
                colour::OBSTACLE.into()
            },
            stroke: "#777777".into(),
            dashed,
        });
        self
    }

    /// Straight obstacles (walls, boxes' sides) as thick grey lines.
    pub fn walls(&mut self, segments: &[crate::world::segment::Segment]) -> &mut Panel {
        for w in segments {
            self.items.push(Item::Line {
                points: vec![w.a, w.b],
                stroke: "#777777".into(),
                width: 3.0,
                dashed: false,
            });
        }
        self
    }

    /// The goal as a small square.
    pub fn goal(&mut self, g: Point) -> &mut Panel {
        self.items.push(Item::Square {
            c: g,
            half: 0.18,
            fill: colour::GOAL_MARK.into(),
        });
        self
    }

    /// A start as a triangle (the paper's convention).
    pub fn start(&mut self, s: Point) -> &mut Panel {
        self.items.push(Item::Triangle {
            c: s,
            size: 0.22,
            fill: colour::START.into(),
        });
        self
    }

    /// A polyline through `points`.
    pub fn path(&mut self, points: &[Point], stroke: &str, dashed: bool) -> &mut Panel {
        if points.len() >= 2 {
            self.items.push(Item::Line {
                points: points.to_vec(),
                stroke: stroke.into(),
                width: 1.6,
                dashed,
            });
        }
        self
    }

    /// An arrow from `from` to `to` with a small dot at its tail (Fig. 6B's "little circles").
    pub fn arrow(&mut self, from: Point, to: Point, stroke: &str) -> &mut Panel {
        self.items.push(Item::Dot {
            c: from,
            r_px: 1.4,
            fill: stroke.into(),
        });
        self.items.push(Item::Arrow {
            from,
            to,
            stroke: stroke.into(),
        });
        self
    }

    /// A dot of `r_px` pixels.
    pub fn dot(&mut self, c: Point, r_px: f64, fill: &str) -> &mut Panel {
        self.items.push(Item::Dot {
            c,
            r_px,
            fill: fill.into(),
        });
        self
    }

    /// A line of text under the panel.
    pub fn note(&mut self, text: impl Into<String>) -> &mut Panel {
        self.notes.push(text.into());
        self
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Figure {
    pub fn new(title: impl Into<String>) -> Figure {
        Figure {
            title: title.into(),
            ..Default::default()
        }
    }

    /// Adds a legend entry: a colour and what it means.
    pub fn legend(&mut self, colour: &str, text: &str) -> &mut Figure {
        self.legend.push((colour.into(), text.into()));
        self
    }

    /// The SVG document.
    pub fn render(&self) -> String {
        let n = self.panels.len().max(1) as f64;
        let notes = self.panels.iter().map(|p| p.notes.len()).max().unwrap_or(0) as f64;
        let width = n * (PANEL_PX + MARGIN) + MARGIN;
        let legend_h = if self.legend.is_empty() { 0.0 } else { 22.0 };
        let height = TITLE_PX + TITLE_PX + PANEL_PX + notes * NOTE_PX + legend_h + 2.0 * MARGIN;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(
            s,
            r#"<rect width="100%" height="100%" fill="white"/><text x="{MARGIN}" y="{:.1}" font-size="15" font-weight="bold">{}</text>"#,
            MARGIN + 6.0,
            esc(&self.title)
        );
        for (i, p) in self.panels.iter().enumerate() {
            let x0 = MARGIN + i as f64 * (PANEL_PX + MARGIN);
            let y0 = MARGIN + TITLE_PX + TITLE_PX;
            panel_svg(&mut s, p, x0, y0);
        }
        if !self.legend.is_empty() {
            let y = height - MARGIN - 4.0;
            let mut x = MARGIN;
            for (c, t) in &self.legend {
                let _ = writeln!(
                    s,
                    r#"<rect x="{x:.1}" y="{:.1}" width="14" height="4" fill="{c}"/><text x="{:.1}" y="{y:.1}">{}</text>"#,
                    y - 5.0,
                    x + 18.0,
                    esc(t)
                );
                x += 26.0 + 6.5 * t.chars().count() as f64;
            }
        }
        s.push_str("</svg>\n");
        s
    }
}

/// Where a panel stands on the page and how many pixels a workspace unit is.
struct View {
    room: Room,
    x0: f64,
    y0: f64,
    scale: f64,
}

impl View {
    fn new(room: Room, x0: f64, y0: f64) -> View {
        let (w, h) = room.size();
        View {
            room,
            x0,
            y0,
            scale: PANEL_PX / w.max(h),
        }
    }

    /// A workspace point in page pixels (y pointing down).
    fn px(&self, q: Point) -> (f64, f64) {
        (
            self.x0 + (q.x - self.room.x0) * self.scale,
            self.y0 + (self.room.y1 - q.y) * self.scale,
        )
    }
}

/// One panel: its title, the room's frame, what is drawn in it (clipped to the room), and
/// the notes under it.
fn panel_svg(s: &mut String, p: &Panel, x0: f64, y0: f64) {
    let v = View::new(p.room, x0, y0);
    room_svg(s, &p.title, &v);
    let _ = writeln!(s, r#"<g clip-path="url(#c{x0:.0})">"#);
    for it in &p.items {
        item_svg(s, it, &v);
    }
    s.push_str("</g></g>\n");
    notes_svg(s, &p.notes, &v);
}

/// The panel's title, the clip path of its room and the room's frame (opens the panel's
/// group).
fn room_svg(s: &mut String, title: &str, v: &View) {
    let (w, h) = v.room.size();
    let (x0, y0, scale) = (v.x0, v.y0, v.scale);
    let _ = writeln!(
        s,
        r#"<text x="{x0:.1}" y="{:.1}" font-size="13">{}</text>"#,
        y0 - 7.0,
        esc(title)
    );
    let _ = writeln!(
        s,
        r##"<g><clipPath id="c{x0:.0}"><rect x="{x0:.1}" y="{y0:.1}" width="{:.1}" height="{:.1}"/></clipPath><rect x="{x0:.1}" y="{y0:.1}" width="{:.1}" height="{:.1}" fill="#fcfcfc" stroke="black" stroke-width="1.5"/>"##,
        w * scale,
        h * scale,
        w * scale,
        h * scale
    );
}

fn item_svg(s: &mut String, it: &Item, v: &View) {
    match it {
        Item::Disc {
            c,
            r,
            fill,
            stroke,
            dashed,
        } => disc_svg(s, v.px(*c), r * v.scale, fill, stroke, *dashed),
        Item::Square { c, half, fill } => square_svg(s, v.px(*c), half * v.scale, fill),
        Item::Triangle { c, size, fill } => triangle_svg(s, v.px(*c), size * v.scale, fill),
        Item::Line {
            points,
            stroke,
            width,
            dashed,
        } => line_svg(s, points, v, stroke, *width, *dashed),
        Item::Arrow { from, to, stroke } => arrow_svg(s, v.px(*from), v.px(*to), stroke),
        Item::Dot { c, r_px, fill } => {
            let (cx, cy) = v.px(*c);
            let _ = writeln!(
                s,
                r#"<circle cx="{cx:.2}" cy="{cy:.2}" r="{r_px:.2}" fill="{fill}"/>"#
            );
        }
    }
}

/// `attribute` when `dashed`, else nothing.
fn dasharray(dashed: bool, attribute: &'static str) -> &'static str {
    if dashed { attribute } else { "" }
}

/// An obstacle of `r` pixels, outlined only when `dashed`.
fn disc_svg(s: &mut String, (cx, cy): (f64, f64), r: f64, fill: &str, stroke: &str, dashed: bool) {
    let dash = dasharray(dashed, r#" stroke-dasharray="4 3""#);
    let _ = writeln!(
        s,
        r#"<circle cx="{cx:.2}" cy="{cy:.2}" r="{r:.2}" fill="{fill}" stroke="{stroke}"{dash}/>"#
    );
}

/// The goal's square, `hp` pixels from its centre to a side.
fn square_svg(s: &mut String, (cx, cy): (f64, f64), hp: f64, fill: &str) {
    let _ = writeln!(
        s,
        r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{fill}" stroke="black"/>"#,
        cx - hp,
        cy - hp,
        2.0 * hp,
        2.0 * hp
    );
}

/// A start's triangle, pointing up, `a` pixels from its centre to its tip.
fn triangle_svg(s: &mut String, (cx, cy): (f64, f64), a: f64, fill: &str) {
    let _ = writeln!(
        s,
        r#"<polygon points="{:.2},{:.2} {:.2},{:.2} {:.2},{:.2}" fill="{fill}"/>"#,
        cx,
        cy - a,
        cx - 0.87 * a,
        cy + 0.5 * a,
        cx + 0.87 * a,
        cy + 0.5 * a
    );
}

/// A path's polyline.
fn line_svg(s: &mut String, points: &[Point], v: &View, stroke: &str, width: f64, dashed: bool) {
    let pts: Vec<String> = points
        .iter()
        .map(|q| {
            let (x, y) = v.px(*q);
            format!("{x:.2},{y:.2}")
        })
        .collect();
    let dash = dasharray(dashed, r#" stroke-dasharray="5 3""#);
    let _ = writeln!(
        s,
        r#"<polyline points="{}" fill="none" stroke="{stroke}" stroke-width="{width}" stroke-linejoin="round"{dash}/>"#,
        pts.join(" ")
    );
}

/// A situation-action arrow with its head (none when shorter than half a pixel).
fn arrow_svg(s: &mut String, (x1, y1): (f64, f64), (x2, y2): (f64, f64), stroke: &str) {
    let (dx, dy) = (x2 - x1, y2 - y1);
    let len = (dx * dx + dy * dy).sqrt();
    if len < 0.5 {
        return;
    }
    let (ux, uy) = (dx / len, dy / len);
    let head = 4.0f64.min(len * 0.5);
    let (lx, ly) = (
        x2 - head * ux + 0.5 * head * uy,
        y2 - head * uy - 0.5 * head * ux,
    );
    let (rx, ry) = (
        x2 - head * ux - 0.5 * head * uy,
        y2 - head * uy + 0.5 * head * ux,
    );
    let _ = writeln!(
        s,
        r#"<path d="M{x1:.2},{y1:.2}L{x2:.2},{y2:.2}M{lx:.2},{ly:.2}L{x2:.2},{y2:.2}L{rx:.2},{ry:.2}" fill="none" stroke="{stroke}" stroke-width="0.9"/>"#
    );
}

/// The lines of text under the panel.
fn notes_svg(s: &mut String, notes: &[String], v: &View) {
    let (_, h) = v.room.size();
    for (i, n) in notes.iter().enumerate() {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}">{}</text>"#,
            v.x0,
            v.y0 + h * v.scale + 14.0 + i as f64 * NOTE_PX,
            esc(n)
        );
    }
}

/// A grouped bar chart on a log₁₀ axis (Table 3 beside the paper): one group per label, one
/// bar per series. Values ≤ 0 or not finite are left out.
pub fn log_bar_chart(
    title: &str,
    y_label: &str,
    labels: &[String],
    series: &[(&str, &str, Vec<f64>)],
) -> String {
    let (left, right, top, bottom) = (60.0, 14.0, 40.0, 60.0);
    let group_w = 34.0;
    let width = left + right + group_w * labels.len().max(1) as f64;
    let height = 320.0;
    let plot_h = height - top - bottom;
    let vals = series
        .iter()
        .flat_map(|s| s.2.iter())
        .filter(|v| v.is_finite() && **v > 0.0);
    let (lo, hi) = vals.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(*v), hi.max(*v))
    });
    let (lo, hi) = if hi > 0.0 {
        (
            lo.log10().floor(),
            hi.log10().ceil().max(lo.log10().floor() + 1.0),
        )
    } else {
        (0.0, 1.0)
    };
    let y = |v: f64| top + plot_h * (1.0 - (v.log10() - lo) / (hi - lo));
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(
        out,
        r#"<rect width="100%" height="100%" fill="white"/><text x="{left}" y="20" font-size="14" font-weight="bold">{}</text>"#,
        esc(title)
    );
    let mut e = lo as i32;
    while f64::from(e) <= hi {
        let yy = y(10f64.powi(e));
        let _ = writeln!(
            out,
            r##"<line x1="{left}" y1="{yy:.1}" x2="{:.1}" y2="{yy:.1}" stroke="#dddddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">1e{e}</text>"##,
            width - right,
            left - 4.0,
            yy + 4.0
        );
        e += 1;
    }
    let _ = writeln!(
        out,
        r#"<text x="14" y="{:.1}" transform="rotate(-90 14 {:.1})" text-anchor="middle">{}</text>"#,
        top + plot_h / 2.0,
        top + plot_h / 2.0,
        esc(y_label)
    );
    let bw = (group_w - 6.0) / series.len().max(1) as f64;
    for (g, label) in labels.iter().enumerate() {
        let gx = left + g as f64 * group_w + 3.0;
        for (k, (_, c, v)) in series.iter().enumerate() {
            if let Some(v) = v.get(g).filter(|v| v.is_finite() && **v > 0.0) {
                let yy = y(*v);
                let _ = writeln!(
                    out,
                    r#"<rect x="{:.1}" y="{yy:.1}" width="{:.1}" height="{:.1}" fill="{c}"><title>{} {}: {v:.0}</title></rect>"#,
                    gx + k as f64 * bw,
                    bw - 1.0,
                    (top + plot_h - yy).max(0.0),
                    esc(label),
                    esc(series[k].0)
                );
            }
        }
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            gx + (group_w - 6.0) / 2.0,
            top + plot_h + 14.0,
            esc(label)
        );
    }
    let mut lx = left;
    for (name, c, _) in series {
        let _ = writeln!(
            out,
            r#"<rect x="{lx:.1}" y="{:.1}" width="12" height="10" fill="{c}"/><text x="{:.1}" y="{:.1}">{}</text>"#,
            height - 22.0,
            lx + 16.0,
            height - 13.0,
            esc(name)
        );
        lx += 30.0 + 6.5 * name.chars().count() as f64;
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_a_well_formed_document_with_every_item() {
        let mut f = Figure::new("t <1>");
        let mut p = Panel::workspace(
            "p",
            Room::PAPER,
            &[Circle::new(3.0, 6.0, 0.75)],
            Point::new(8.0, 8.0),
        );
        p.start(Point::new(3.0, 3.0))
            .path(
                &[Point::new(3.0, 3.0), Point::new(8.0, 8.0)],
                colour::GOAL,
                false,
            )
            .arrow(Point::new(1.0, 1.0), Point::new(1.3, 1.3), colour::ARROW)
            .note("n");
        f.panels.push(p);
        f.legend(colour::GOAL, "goal");
        let s = f.render();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        for tag in ["<circle", "<rect", "<polygon", "<polyline", "<path"] {
            assert!(s.contains(tag), "{tag}");
        }
        assert!(s.contains("t &lt;1&gt;"));
        // y is flipped: the goal (8, 8) is drawn above the start (3, 3).
        assert_eq!(s.matches("<polyline").count(), 1);
    }

    #[test]
    fn bar_chart_draws_one_bar_per_positive_value() {
        let labels = vec!["a".to_string(), "b".to_string()];
        let s = log_bar_chart(
            "t",
            "y",
            &labels,
            &[
                ("x", "#000", vec![10.0, 1000.0]),
                ("z", "#111", vec![f64::NAN, 5.0]),
            ],
        );
        assert_eq!(s.matches("<title>").count(), 3);
        assert!(s.contains(">1e3<") && s.contains(">1e0<"));
    }
}
