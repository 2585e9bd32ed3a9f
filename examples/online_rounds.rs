//! Scratch: measure the on-line learner over rounds (not part of the product).
use reflex_nav::geometry::Point;
use reflex_nav::model::Model;
use reflex_nav::online_learning::{OnlineConfig, OnlineLearner, simulate_episode};
use reflex_nav::workspace::Workspace;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let ws = Workspace::load(std::path::Path::new(&a[1])).unwrap();
    let model = Model::load(std::path::Path::new("config/models/paper.yaml")).unwrap();
    let rounds: usize = a[2].parse().unwrap();
    let seed: u64 = a[3].parse().unwrap();
    let starts: Vec<Point> = if a.len() > 4 {
        a[4].split(';')
            .map(|t| {
                let v: Vec<f64> = t.split(',').map(|x| x.parse().unwrap()).collect();
                Point::new(v[0], v[1])
            })
            .collect()
    } else {
        ws.training_starts.clone()
    };
    let mut c = OnlineConfig::default();
    let e = |k: &str, d: f64| std::env::var(k).ok().map_or(d, |v| v.parse().unwrap());
    c.sigma_initial = e("SI", c.sigma_initial);
    c.sigma_max = e("SM", c.sigma_max);
    c.deterministic_episodes = e("DE", c.deterministic_episodes as f64) as usize;
    c.stochastic_episodes = e("SE", c.stochastic_episodes as f64) as usize;
    let mut l = OnlineLearner::new(model.to_agent(), c);
    let mut rng = reflex_nav::rng::seeded(seed);
    for r in 0..rounds {
        let mut line = String::new();
        let mut g = 0;
        for s in &starts {
            let rep = simulate_episode(&mut l, &ws, *s, &mut rng);
            if rep.ending == reflex_nav::online_learning::Ending::Goal {
                g += 1;
            }
            line.push_str(&format!(
                " {}{}",
                &format!("{:?}", rep.ending)[..1],
                &rep.phase.name()[..1]
            ));
            if std::env::var("V").is_ok() {
                eprintln!("{}", l.take_notes().join("\n"));
            }
        }
        println!("round {} goals {}/{}:{}", r + 1, g, starts.len(), line);
    }
    println!("{:?}", l.stats());
    let m = Model::from_agent(l.best(), model.seed, model.training.clone());
    m.save(std::path::Path::new("target/ol/best.yaml")).unwrap();
}
