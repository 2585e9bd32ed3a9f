//! Fig. 10 (§5.2.3, SPEC.md D13): the trained path-finder with 20 % white noise on what it
//! perceives. Panel A perturbs the input signals ia, r¹…r⁴; panel B the basic sensory inputs
//! ia, r_a, r_b, r_c of every obstacle, before eqs. 39–40 combine them. Each noisy quantity
//! q becomes q·(1 + ν), ν ~ U(−a, a), drawn per quantity per step; signals are clamped to
//! [0, 1]. The reinforcement and collisions use the true workspace.

use super::maps::{Rates, outcome_colour, path_legend, path_with, valid_starts};
use super::{OutFile, Params, Report, Ticker, par_runs_sharded};
use crate::figures::svg::{Figure, Panel};
use crate::pathfinder::agent::Agent;
use crate::pathfinder::constants::SignalConstants;
use crate::pathfinder::encoding::{
    Signals, attraction, encode, encode_factors, obstacle_factors, segment_factors,
};
use crate::pathfinder::paths::{PathResult, Perception};
use crate::rng::Rng;
use crate::training::model::Model;
use crate::world::geometry::Point;
use crate::world::scene::Scene;
use rand::RngExt;
use std::fmt::Write;

/// Where the noise goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Panel10 {
    /// ia, r¹, r², r³, r⁴.
    Signals,
    /// ia, r_a, r_b, r_c.
    Sensors,
}

/// A noisy perception (D13).
pub struct Noisy<'a> {
    pub panel: Panel10,
    pub amplitude: f64,
    pub k: SignalConstants,
    pub rng: &'a mut Rng,
}

impl Noisy<'_> {
    fn nu(&mut self, q: f64) -> f64 {
        let a = self.amplitude;
        if a == 0.0 {
            return q;
        }
        q * (1.0 + self.rng.random_range(-a..a))
    }
}

impl Perception for Noisy<'_> {
    fn perceive(&mut self, robot: Point, goal: Point, obstacles: Scene<'_>) -> Signals {
        let k = self.k;
        match self.panel {
            Panel10::Signals => {
                let s = encode(robot, goal, obstacles, &k);
                let ia = self.nu(s.ia).clamp(0.0, 1.0);
                let r = s.r.map(|x| self.nu(x).clamp(0.0, 1.0));
                Signals { ia, r }
            }
            Panel10::Sensors => {
                let ia = self
                    .nu(attraction((goal - robot).norm(), &k))
                    .clamp(0.0, 1.0);
                let circles = obstacles.circles.iter();
                let segments = obstacles.segments.iter();
                let factors: Vec<_> = (circles.map(|o| obstacle_factors(robot, goal, o, &k)))
                    .chain(segments.map(|s| segment_factors(robot, goal, s, &k)))
                    .map(|mut f| {
                        f.ra = self.nu(f.ra);
                        f.rb = self.nu(f.rb);
                        f.rc = self.nu(f.rc);
                        f
                    })
                    .collect();
                let s = encode_factors(ia, factors, &k);
                Signals {
                    ia: s.ia,
                    r: s.r.map(|x| x.clamp(0.0, 1.0)),
                }
            }
        }
    }
}

fn noisy_paths(
    agent: &Agent,
    p: &Params,
    starts: &[Point],
    panel: Option<Panel10>,
    rng: &mut Rng,
) -> Vec<(Point, PathResult)> {
    let ws = &p.workspace;
    starts
        .iter()
        .map(|s| {
            let r = match panel {
                None => path_with(agent, ws, *s, None),
                Some(panel) => {
                    let mut n = Noisy {
                        panel,
                        amplitude: p.settings.noise.amplitude,
                        k: agent.constants.signals,
                        rng,
                    };
                    path_with(agent, ws, *s, Some(&mut n))
                }
            };
            (*s, r)
        })
        .collect()
}

/// Fig. 10 with `p.runs` noisy repetitions of the paths from every training start.
pub fn run(p: &Params, model: &Model, tick: Ticker<'_>) -> Report {
    let agent = model.to_agent();
    let ws = &p.workspace;
    let starts = valid_starts(ws, p);
    let variants = [
        ("none", None),
        ("A: signals", Some(Panel10::Signals)),
        ("B: sensors", Some(Panel10::Sensors)),
    ];
    let mut rates = Vec::new();
    let mut figure = Figure::new(format!(
        "Fig. 10: {:.0} % noise; A on ia, r1..r4; B on ia, ra, rb, rc",
        100.0 * p.settings.noise.amplitude
    ));
    for (vi, (label, panel)) in variants.iter().enumerate() {
        let runs = par_runs_sharded(p, 1000 + vi as u64, p.runs, tick, |_, rng| {
            noisy_paths(&agent, p, &starts, *panel, rng)
        });
        let per_run: Vec<Rates> = runs.iter().map(|r| Rates::of(ws, &agent, r)).collect();
        let pooled = Rates::pool(&per_run);
        if panel.is_some() {
            let mut pa = Panel::workspace(
                format!("{label}: paths (run 0) and map"),
                ws.room,
                &ws.obstacles,
                ws.goal,
            );
            for (s, r) in &runs[0] {
                pa.path(&r.points, outcome_colour(r.outcome), false);
                pa.start(*s);
            }
            // The map with noise: one noisy perception per grid point.
            let mut rng = p.rng(1100 + vi as u64, 0);
            let mut n = Noisy {
                panel: panel.unwrap_or(Panel10::Signals),
                amplitude: p.settings.noise.amplitude,
                k: agent.constants.signals,
                rng: &mut rng,
            };
            noisy_map(&mut pa, &agent, p, &mut n);
            pa.note(format!(
                "over {} runs: goal {:.0} %, qo {:.0} %",
                p.runs,
                100.0 * pooled.goal,
                100.0 * pooled.qo
            ));
            figure.panels.push(pa);
        }
        rates.push((label.to_string(), pooled));
    }
    path_legend(&mut figure);
    let mut md = format!(
        "The trained path-finder ({} of the model file) from the {} training starts, {} noisy \
         repetitions each, noise ±{:.0} % (D13):\n\n| noise | {}\n|---|---|---|---|---|---|---|\n",
        model.version,
        starts.len(),
        p.runs,
        100.0 * p.settings.noise.amplitude,
        super::maps::RATES_HEADER
    );
    let mut csv = String::from("noise,paths,goal,qo,acceptable,collision,timeout\n");
    for (label, r) in &rates {
        let _ = writeln!(md, "| {label} | {}", r.md_cells());
        let _ = writeln!(
            csv,
            "{label},{},{:.4},{:.4},{:.4},{:.4},{:.4}",
            r.paths, r.goal, r.qo, r.acceptable, r.collision, r.timeout
        );
    }
    md.push_str(
        "\nThe paper reports that the maps with noise are very similar to the noiseless one and \
         that noise on the sensory inputs (B) hurts less than noise on the signals (A), because \
         the preprocessing of eqs. 39–40 damps it.\n\n![Fig. 10]({dir}/fig10.svg)\n",
    );
    let json: Vec<serde_json::Value> = rates
        .iter()
        .map(|(l, r)| serde_json::json!({"noise": l, "rates": r}))
        .collect();
    Report {
        name: "noise".into(),
        json: serde_json::json!({"amplitude": p.settings.noise.amplitude, "runs": p.runs, "starts": starts.len(), "variants": json}),
        markdown: md,
        files: vec![
            OutFile {
                name: "fig10.svg".into(),
                contents: figure.render(),
            },
            OutFile {
                name: "noise.csv".into(),
                contents: csv,
            },
        ],
    }
}

fn noisy_map(panel: &mut Panel, agent: &Agent, p: &Params, n: &mut Noisy<'_>) {
    let ws = &p.workspace;
    let m = &p.settings.map;
    let k = agent.constants.signals;
    let mut unused = crate::rng::seeded(0);
    for q in super::maps::grid_points(ws, m.grid_step, 0.05, 0.3) {
        let s = n.perceive(q, ws.goal, ws.scene());
        let d = agent.act_on(
            s,
            q,
            ws.goal,
            &ws.obstacles,
            crate::pathfinder::network::Units::Deterministic,
            &mut unused,
        );
        let drawn = d.displacement / k.perception_range * m.arrow_length;
        let c = if crate::world::scene::step_clearance(q, d.target, &ws.obstacles, &ws.room)
            .is_none()
        {
            crate::figures::svg::colour::COLLISION
        } else {
            crate::figures::svg::colour::ARROW
        };
        panel.arrow(q, q + drawn, c);
    }
}
