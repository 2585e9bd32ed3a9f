use reflex_nav::*;
fn main() {
    let ws = workspace::Workspace::paper();
    let mut c = config::Constants::paper();
    c.learning.k_sigma = 1.0;
    let args: Vec<String> = std::env::args().collect();
    let mf = args.get(1).map(|s| s == "mf").unwrap_or(false);
    for seed in 1..6 {
        let mut rng = rng::seeded(seed);
        let mut agent = agent::Agent::fresh(version::Version::BEST, c, &mut rng);
        // phase 1 on (1,9)
        let s1 = geometry::Point::new(1.0, 9.0);
        let t = trainer::Task { start: s1, criteria: trainer::start_criteria(&ws, s1, &c), enough_experience: 1, max_steps: 1_000_000 };
        let r = trainer::discover_stable_qo_path(&mut agent, &ws, &t, trainer::Reinit::Fresh, &mut rng);
        let p = if mf { network::Principle::ModularFunctionality } else { network::Principle::ExtensionHomogeneity };
        agent.generator = network::StepGenerator::with_hidden(&agent.generator, p, 4, 0.5, &mut rng);
        let s2 = geometry::Point::new(3.0, 3.0);
        let t = trainer::Task { start: s2, criteria: trainer::start_criteria(&ws, s2, &c), enough_experience: 3, max_steps: 3_000_000 };
        let snap = agent.clone();
        let r2 = trainer::discover_stable_qo_path(&mut agent, &ws, &t, trainer::Reinit::Restore(&snap), &mut rng);
        let v = trainer::verify(&agent, &ws, s1);
        println!("seed {seed}: phase1 {} steps; phase2 (3,3) {:?}; (1,9) after: {:?} len {:.2}", r.steps, (r2.success, r2.steps, r2.reinitialisations, r2.failed_stochastic_phases), v.outcome, v.length);
    }
}
