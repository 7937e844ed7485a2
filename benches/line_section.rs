//! Speed of the monolithic LineSection: a 5-span section (3 in-plane + 3 out-of-plane + 1 twist
//! modes per span, four suspension strings, two dead ends) in turbulent wind (the default field:
//! U_mean = 10 m/s, I_u = 0.15, Kaimal), co-simulation steps of 20 ms by the model's own
//! Dormand–Prince (rel_tol 1e-6), on one core: simulated seconds per wall-clock second, the
//! median of 3 runs of 20 s each after a 2 s warm-up. Run: `cargo bench --bench line_section`.

use std::path::PathBuf;
use std::time::Instant;

use icedsection::fmi::Variables;
use icedsection::models::line::{Line, LineModel};

fn at(name: &str) -> u32 {
    Line::table().by_name(name).expect("declared").vr
}

fn main() {
    let resources = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources");
    let mut m = LineModel::new(Some(resources));
    m.set_integer(at("n_spans"), 5).unwrap();
    for j in 1..=5 {
        for (name, n) in [("n_in", 3), ("n_out", 3), ("n_twist", 1)] {
            m.set_integer(at(&format!("span{j}.{name}")), n).unwrap();
        }
    }
    m.exit_initialization().unwrap();
    let h = 0.02;
    let mut t = 0.0;
    let mut run = |m: &mut LineModel, seconds: f64| {
        let start = Instant::now();
        for _ in 0..(seconds / h).round() as usize {
            m.do_step(t, h).unwrap();
            t += h;
        }
        seconds / start.elapsed().as_secs_f64()
    };
    run(&mut m, 2.0);
    let mut rates: Vec<f64> = (0..3).map(|_| run(&mut m, 20.0)).collect();
    rates.sort_by(f64::total_cmp);
    println!(
        "LineSection, 5 spans x (3+3+1) modes, turbulent wind, 20 ms steps: {:.2} simulated s per wall s (runs: {:?})",
        rates[1],
        rates.iter().map(|r| format!("{r:.2}")).collect::<Vec<_>>()
    );
}
