//! The project's own scenes stay inside the limits a scene is validated against: every run
//! that a reproduction plans, at both fidelities, passes [`SceneSpec::validate`].

use restitution::harness::{Fidelity, Job, Plan, RunConfig};
use restitution::reproductions;

#[test]
fn every_planned_scene_validates() {
    let mut worst_steps = (0.0f64, String::new());
    let mut count = 0;
    for case in reproductions::all() {
        for fidelity in [Fidelity::Quick, Fidelity::Full] {
            let plan = Plan::of(case, &RunConfig::new(fidelity));
            for spec in &plan.specs {
                let (scene, impact) = match &spec.job {
                    Job::Impact { scene, .. } => (scene, true),
                    Job::DiskOnWall(d) => (&d.scene, false),
                    _ => continue,
                };
                count += 1;
                let steps = scene.stop.t_max / scene.dt;
                if impact && steps > worst_steps.0 {
                    worst_steps = (steps, format!("{} {}", case.id(), spec.label));
                }
                if let Err(e) = scene.validate() {
                    panic!("{} ({fidelity}) {}: {e}", case.id(), spec.label);
                }
            }
        }
    }
    eprintln!("{count} scenes; most steps t_max/dt = {:.3e} ({})", worst_steps.0, worst_steps.1);
}
