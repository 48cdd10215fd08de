//! `mps-tank rao`: the linear model's transfer functions from a scene file, printed as CSV.
//! Below the first mode the roll moment per unit roll is M0 + c omega^2; its first two rows,
//! extrapolated to omega = 0, give M0, the tilted tank's static moment, the weight at the level
//! liquid's centroid, rho g b (L^3 / 12 + L h (h / 2 - z_pivot)). The amplitudes themselves are
//! tested against settled time-domain runs in `modal::transfer`.

use std::process::Command;

#[test]
fn the_transfer_functions_of_the_anti_roll_tank_print_and_start_from_the_static_moment() {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new(env!("CARGO_BIN_EXE_mps-tank"))
        .args(["rao", &format!("{root}/examples/anti_roll_tank.toml")])
        .output()
        .expect("mps-tank runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.contains("damping ratio 0.00248") && header.contains("laminar"),
        "{header}"
    );
    let roll: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| l.starts_with("roll,"))
        .map(|l| l.split(',').skip(1).map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(roll.len(), 141);
    // 0.8 m x 0.3 m breadth, 0.12 m of water, pivot 0.35 m below the bottom.
    let (l, b, h, zp) = (0.8, 0.3, 0.12, -0.35);
    let static_moment = 1000.0 * 9.81 * b * (l * l * l / 12.0 + l * h * (h / 2.0 - zp));
    let (w0, m0, w1, m1) = (roll[0][0], roll[0][6], roll[1][0], roll[1][6]);
    let at_rest = (m0 * w1 * w1 - m1 * w0 * w0) / (w1 * w1 - w0 * w0);
    let off = (at_rest - static_moment) / static_moment;
    println!(
        "roll moment {m0:.2} N m/rad at {w0:.3} rad/s, {m1:.2} at {w1:.3}: at rest {at_rest:.2}, \
         static {static_moment:.2} ({:+.3} %)",
        100.0 * off
    );
    assert!(off.abs() < 0.005, "{at_rest} vs {static_moment}");
    assert!(
        roll[0][7].abs() < 1.0,
        "in phase with the roll at low frequency"
    );
}
