//! Load time of the coefficient-table parser against the number of rows, for a valid table (Re
//! blocks of 100 rows 3.6° apart) and for the invalid table of issue 13 (rows
//! `k % 360, 1.1, 0.1, 0.01, 1000 + k`: every row a new Reynolds number, rejected with "need at
//! least 4 distinct angles"). Both must grow linearly. Run: `cargo bench --bench table_parse`
//! (`-- 1000000` for the largest size only). Reports the median of 3 parses of the text in memory
//! (the file read itself is not timed).

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use icedsection::physics::AeroTable;

fn valid(rows: usize) -> String {
    let mut s = String::from("Re,alpha_deg,CD,CL,CM\n");
    for k in 0..rows {
        let a = 3.6 * (k % 100) as f64;
        let re = 1000.0 * 1.001f64.powi((k / 100) as i32);
        let x = a.to_radians();
        s.push_str(&format!(
            "{re},{a},{},{},0.01\n",
            1.1 + 0.1 * x.cos(),
            0.3 * x.sin()
        ));
    }
    s
}

fn invalid(rows: usize) -> String {
    let mut s = String::from("alpha_deg,CD,CL,CM,Re\n");
    for k in 0..rows {
        s.push_str(&format!("{},1.1,0.1,0.01,{}\n", k % 360, 1000 + k));
    }
    s
}

fn time_parse(text: &str) -> (f64, bool) {
    let mut times = Vec::new();
    let mut ok = false;
    for _ in 0..3 {
        let t = Instant::now();
        ok = black_box(AeroTable::parse(black_box(text), Path::new("bench.csv"))).is_ok();
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    (times[1], ok)
}

fn main() {
    let sizes: Vec<usize> = match std::env::args().nth(1).and_then(|a| a.parse().ok()) {
        Some(n) => vec![n],
        None => vec![1_000, 10_000, 100_000, 1_000_000],
    };
    println!(
        "{:>9} {:>10} {:>12} {:>12} {:>12}",
        "rows", "table", "bytes", "seconds", "us/row"
    );
    for &n in &sizes {
        for (name, text) in [("valid", valid(n)), ("invalid", invalid(n))] {
            let (secs, ok) = time_parse(&text);
            assert_eq!(ok, name == "valid", "{name} table of {n} rows");
            println!(
                "{n:>9} {name:>10} {:>12} {secs:>12.4} {:>12.3}",
                text.len(),
                1e6 * secs / n as f64
            );
        }
    }
}
