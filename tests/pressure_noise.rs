//! Pressure noise in smooth forced sloshing, the chart's measure (`validation::Case::PressureNoise`:
//! a 1 m tank 0.3 m deep swayed by 1 cm at 0.8 of its first frequency, the wall sensor's residual
//! about its 0.1 s moving average over the half range of that average). In the smooth scheme
//! (kernel radius 2.6, the pair collision, a density feedback of fixed time) and with the wider
//! kernel 3.1 and the pair collision at l0 = 0.01 m it must stay within the 5 % that issue 16
//! asks for; they measured 3.6 and 3.3 % (docs/validation.md#pressure-noise), and
//! rounding-level variants of one setting scatter by about a tenth of their value.

use mps_tank::study::validation::{self, Case};

/// The chart's variants, so that the test and the chart's rows measure one setting each.
const VARIANTS: [&str; 2] = ["smooth", "improved+radius-3.1+pair-collision"];

#[test]
fn smooth_sloshing_pressure_is_quiet_in_the_smooth_scheme_and_with_the_widest_kernel() {
    for name in VARIANTS {
        let variant = validation::Variant::parse(name).unwrap_or_else(|e| panic!("{e}"));
        let result = validation::run(Case::PressureNoise, &variant, 0.01)
            .unwrap_or_else(|e| panic!("{name}, pressure-noise case: {e}"));
        println!(
            "{name}: pressure noise {:.2} % ({})",
            100.0 * result.error,
            result.detail
        );
        assert!(
            result.error <= 0.05,
            "{name}: pressure noise {:.2} % above 5 %: {}",
            100.0 * result.error,
            result.detail
        );
    }
}
