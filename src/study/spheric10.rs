//! SPHERIC Test 10, lateral water impact (Souto-Iglesias, Botia-Vera et al.): a 0.900 m x
//! 0.508 m tank with 93 mm of water rolled 4 degrees about the centre of its bottom at 0.85 of
//! its first natural period; the impact of the sloshing wave on a sensor on the left wall at the
//! still-water line. The experiment repeated it about 100 times, so its peaks have a mean and a
//! scatter (`tests/data/spheric10_impacts.csv`); a simulation is judged the same way, as an
//! ensemble of members whose roll amplitudes differ by a negligible amount.
//!
//! The tank follows the experiment's measured roll (`tests/data/spheric10_roll.csv`, rebuilt by
//! [`RecordedRoll`]): from rest it turns the sensor wall up first, to 3.9 degrees within 0.6 s,
//! and then rolls at about 4 degrees. An event is the largest sensor pressure within one roll
//! period centred where the sensor wall is lowest (theta at a maximum: 1.40, 3.03, 4.66, 6.29
//! and 7.92 s). Event 0, one period after rest, only runs the water up the wall (7 mbar, of which
//! the tilt alone gives 3); the record ends 0.43 s after the fifth low, and the experiment reports
//! four impacts, so its impacts 1-4 are events 1-4, the last window cut at the record's end.

use super::recorded_roll::RecordedRoll;
use super::reference::{self, ImpactStatistics};
use crate::mps::{SceneConfig, SolverSettings, Vec2};
use std::time::Instant;

pub const LENGTH: f64 = 0.9;
pub const HEIGHT: f64 = 0.508;
pub const DEPTH: f64 = 0.093;
pub const BREADTH: f64 = 0.062;
pub const PERIOD: f64 = 1.6295;
/// Kinematic viscosity of the test water [m2/s].
pub const VISCOSITY: f64 = 8.96e-7;
/// Outputs are read every millisecond: each `p_max` then covers the sub-steps of 1 ms.
pub const SAMPLE: f64 = 1e-3;
/// Events simulated: the start-up's run-up and one per experimental impact.
pub const EVENTS: usize = 5;
/// The record's positive angle lowers the right wall; positive theta here lowers the left one.
const RECORD_SIGN: f64 = -1.0;

/// The tank: sensor 1 on the left wall at the still-water line.
pub fn scene() -> SceneConfig {
    SceneConfig {
        tank_length: LENGTH,
        tank_height: HEIGHT,
        tank_breadth: BREADTH,
        fluid_depth: DEPTH,
        viscosity: VISCOSITY,
        pivot: Vec2::new(0.5 * LENGTH, 0.0),
        sensors: vec![Vec2::new(0.0, DEPTH)],
        gauges: vec![],
        ..Default::default()
    }
}

/// The roll of member `member`: the measured roll times (1 + 1e-6 member).
pub fn motion(member: usize) -> Result<RecordedRoll, String> {
    let roll = RecordedRoll::from_csv(reference::SPHERIC10_ROLL, RECORD_SIGN)
        .map_err(|e| format!("tests/data/spheric10_roll.csv: {e}"))?;
    Ok(roll.scaled(1.0 + 1e-6 * member as f64))
}

/// The first `events` event windows \[s\]: one roll period centred on each maximum of theta
/// (the sensor wall lowest), neighbouring windows meeting halfway between their maxima and the
/// last cut at the end of the record.
pub fn event_windows(roll: &RecordedRoll, events: usize) -> Result<Vec<(f64, f64)>, String> {
    let maxima = roll.maxima(SAMPLE);
    if maxima.len() < events {
        return Err(format!(
            "the roll record has {} maxima, {events} events asked for",
            maxima.len()
        ));
    }
    let m = &maxima[..events];
    let windows: Vec<(f64, f64)> = (0..events)
        .map(|k| {
            let start = if k == 0 {
                m[0] - 0.5 * PERIOD
            } else {
                0.5 * (m[k - 1] + m[k])
            };
            let end = if k + 1 == events {
                (m[k] + 0.5 * PERIOD).min(roll.end())
            } else {
                0.5 * (m[k] + m[k + 1])
            };
            (start, end)
        })
        .collect();
    Ok(windows)
}

/// One member's impact peaks \[Pa\], of `p_max` and of the 1 ms `p_mean`, per event.
#[derive(Clone, Debug, PartialEq)]
pub struct MemberPeaks {
    pub p_max: Vec<f64>,
    pub p_mean: Vec<f64>,
    /// When each event's `p_max` peak came \[s\].
    pub peak_at: Vec<f64>,
    pub wall_s: f64,
    pub simulated_s: f64,
    pub substeps: u64,
    pub fluid_particles: usize,
}

/// Runs one member at spacing `l0` with `settings` through the first `events` events (at most
/// `EVENTS`; fewer make a shorter run, for a quick check of the first impacts).
pub fn run_member(
    l0: f64,
    settings: SolverSettings,
    member: usize,
    events: usize,
) -> Result<MemberPeaks, String> {
    let events = events.clamp(1, EVENTS);
    let settings = SolverSettings {
        spacing: l0,
        ..settings
    };
    let mut solver = crate::mps::Solver::new(scene(), settings).map_err(|e| e.to_string())?;
    let roll = motion(member)?;
    let windows = event_windows(&roll, events)?;
    let end = windows[events - 1].1;
    let (mut p_max, mut p_mean) = (vec![0.0f64; events], vec![0.0f64; events]);
    let mut peak_at = vec![0.0f64; events];
    let start = Instant::now();
    let steps = (end / SAMPLE).round() as usize;
    for k in 1..=steps {
        let t = k as f64 * SAMPLE;
        let r = solver
            .advance_to(t, &roll)
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        if let Some(e) = windows.iter().position(|&(a, b)| a < t && t <= b) {
            if r.sensor_max[0] > p_max[e] {
                (p_max[e], peak_at[e]) = (r.sensor_max[0], t);
            }
            p_mean[e] = p_mean[e].max(r.sensor_mean[0]);
        }
    }
    Ok(MemberPeaks {
        p_max,
        p_mean,
        peak_at,
        wall_s: start.elapsed().as_secs_f64(),
        simulated_s: end,
        substeps: solver.substeps_total(),
        fluid_particles: solver.particles().n_fluid,
    })
}

/// One millisecond of a member's run: what the sensor and the tank read, and how much the
/// water moves (a run-up that carries more energy hits harder).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSample {
    /// End of the millisecond \[s\].
    pub t: f64,
    /// Sensor 1, largest and mean over the millisecond's sub-steps \[Pa\].
    pub p_max: f64,
    pub p_mean: f64,
    /// Force of the fluid on the tank (tank frame, y up) \[N\] and its moment about the pivot
    /// \[N m\], means over the millisecond.
    pub force: Vec2,
    pub moment: f64,
    /// Kinetic energy of the fluid (inertial frame, the tank's breadth) at `t` \[J\].
    pub kinetic_energy: f64,
}

/// Member `member`'s time history at spacing `l0`, one sample per millisecond ending in
/// (`from`, `to`] (the run starts from rest at 0 either way). `at_sample` sees the solver at
/// each sample (to write particle frames, say).
pub fn trace(
    l0: f64,
    settings: SolverSettings,
    member: usize,
    from: f64,
    to: f64,
    mut at_sample: impl FnMut(&crate::mps::Solver) -> Result<(), String>,
) -> Result<Vec<TraceSample>, String> {
    let roll = motion(member)?;
    if !(0.0 <= from && from < to && to <= roll.end()) {
        return Err(format!(
            "trace window ({from}, {to}] s: it must lie within the record, 0-{:.2} s, and end after it starts",
            roll.end()
        ));
    }
    let settings = SolverSettings {
        spacing: l0,
        ..settings
    };
    let mut solver = crate::mps::Solver::new(scene(), settings).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for k in 1..=(to / SAMPLE).round() as usize {
        let t = k as f64 * SAMPLE;
        let r = solver
            .advance_to(t, &roll)
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        if t > from + 1e-9 {
            let (p_max, p_mean, force, moment) = (
                r.sensor_max[0],
                r.sensor_mean[0],
                r.force,
                r.planar_moment(),
            );
            out.push(TraceSample {
                t,
                p_max,
                p_mean,
                force,
                moment,
                kinetic_energy: solver.fluid_kinetic_energy(),
            });
            at_sample(&solver)?;
        }
    }
    Ok(out)
}

/// Mean, standard deviation and range of a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    pub mean: f64,
    pub sd: f64,
    pub min: f64,
    pub max: f64,
}

pub fn spread(v: &[f64]) -> Spread {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    Spread {
        mean,
        sd: var.sqrt(),
        min: v.iter().copied().fold(f64::INFINITY, f64::min),
        max: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    }
}

/// An ensemble of `members` members through `events` events, `parallel` at a time (each on one
/// thread).
pub fn run_ensemble(
    l0: f64,
    settings: SolverSettings,
    members: usize,
    parallel: usize,
    events: usize,
) -> Result<Vec<MemberPeaks>, String> {
    let settings = SolverSettings {
        threads: 1,
        ..settings
    };
    let mut out = Vec::with_capacity(members);
    let ids: Vec<usize> = (0..members).collect();
    for batch in ids.chunks(parallel.max(1)) {
        let results: Vec<Result<MemberPeaks, String>> = std::thread::scope(|s| {
            let handles: Vec<_> = batch
                .iter()
                .map(|&m| s.spawn(move || run_member(l0, settings, m, events)))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_else(|_| Err("a member panicked".into())))
                .collect()
        });
        for r in results {
            out.push(r?);
        }
    }
    Ok(out)
}

/// The ensemble of full runs (`EVENTS` events) against the experiment, per aligned impact:
/// (experiment, p_max spread, share of members within 2 sd of the experiment's mean).
pub fn compare(members: &[MemberPeaks]) -> Vec<(ImpactStatistics, Spread, f64)> {
    let peaks: Vec<&[f64]> = members.iter().map(|m| m.p_max.as_slice()).collect();
    compare_peaks(&peaks).expect("a full run has a peak per event")
}

/// [`compare`] on the members' `p_max` peaks per event \[Pa\] alone (event 0 first), as
/// `mps-study --member` prints them; refused when a member has fewer than `EVENTS` peaks.
pub fn compare_peaks(members: &[&[f64]]) -> Result<Vec<(ImpactStatistics, Spread, f64)>, String> {
    if members.is_empty() {
        return Err("no members to compare".into());
    }
    if let Some(m) = members.iter().position(|p| p.len() < EVENTS) {
        return Err(format!(
            "member {m} has {} peaks, a full run has {EVENTS} (event 0 and impacts 1-4)",
            members[m].len()
        ));
    }
    Ok(reference::spheric10_impacts()
        .into_iter()
        .enumerate()
        .map(|(k, exp)| {
            let peaks: Vec<f64> = members.iter().map(|m| m[k + 1]).collect();
            let within = peaks
                .iter()
                .filter(|p| (*p - exp.mean).abs() <= 2.0 * exp.sd)
                .count() as f64
                / peaks.len() as f64;
            (exp, spread(&peaks), within)
        })
        .collect())
}

/// The impact-peak error of an ensemble: the largest |ensemble mean - experiment mean| over the
/// four impacts, in units of the experiment's sd (1 = one experimental sd off).
pub fn impact_error(members: &[MemberPeaks]) -> f64 {
    compare(members)
        .iter()
        .map(|(exp, s, _)| (s.mean - exp.mean).abs() / exp.sd)
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::kinematics::TankMotion;

    #[test]
    fn the_events_are_the_periods_around_the_sensor_walls_lows() {
        let roll = motion(0).unwrap();
        // The measured start turns the sensor wall up first (theta < 0), to 3.9 degrees.
        let first = roll.kinematics(0.6).pose.theta.to_degrees();
        assert!((-4.0..-3.8).contains(&first), "theta(0.6 s) = {first} deg");
        let w = event_windows(&roll, EVENTS).unwrap();
        let lows: Vec<f64> = roll.maxima(SAMPLE)[..EVENTS].to_vec();
        assert!((lows[0] - 1.40).abs() < 0.02, "first low at {} s", lows[0]);
        for k in 0..EVENTS {
            assert!(w[k].0 < lows[k] && lows[k] < w[k].1);
            // The last window is cut at the record's end, 0.43 s after its low.
            assert!(w[k].1 - lows[k] > 0.4);
            let amplitude = roll.kinematics(lows[k]).pose.theta.to_degrees();
            assert!((3.7..4.2).contains(&amplitude), "low {k}: {amplitude} deg");
            if k > 0 {
                assert_eq!(w[k].0, w[k - 1].1);
                assert!((lows[k] - lows[k - 1] - PERIOD).abs() < 0.02);
            }
        }
        assert!(event_windows(&roll, 6).is_err());
        assert_eq!(w[EVENTS - 1].1, roll.end());
    }

    #[test]
    fn an_ensemble_is_judged_per_impact_against_the_experiment() {
        let exp = reference::spheric10_impacts();
        // Two members one sd either side of each impact's mean, a third 3 sd above it.
        let member = |f: f64| -> Vec<f64> {
            std::iter::once(700.0)
                .chain(exp.iter().map(|e| e.mean + f * e.sd))
                .collect()
        };
        let (a, b, c) = (member(-1.0), member(1.0), member(3.0));
        let table = compare_peaks(&[&a, &b, &c]).unwrap();
        assert_eq!(table.len(), 4);
        for (k, (e, s, within)) in table.iter().enumerate() {
            assert_eq!(e, &exp[k]);
            assert!((s.mean - (e.mean + e.sd)).abs() < 1e-9 * e.mean);
            assert!((s.sd - 2.0 * e.sd).abs() < 1e-9 * e.mean);
            assert_eq!((s.min, s.max), (a[k + 1], c[k + 1]));
            assert!((within - 2.0 / 3.0).abs() < 1e-12);
        }
        let short = &a[..EVENTS - 1];
        assert!(
            compare_peaks(&[&a, short])
                .unwrap_err()
                .contains("member 1 has 4 peaks")
        );
        assert!(compare_peaks(&[]).is_err());
    }

    #[test]
    fn a_trace_reads_every_millisecond_and_holds_the_weight_before_the_roll_builds() {
        let l0 = DEPTH / 5.0;
        let settings = SolverSettings::default();
        // The callback sees the solver at each sample's time, and its error ends the trace.
        let mut seen = Vec::new();
        let samples = trace(l0, settings, 0, 0.1, 0.3, |s| {
            seen.push(s.time());
            Ok(())
        })
        .unwrap();
        assert_eq!(samples.len(), 200);
        assert_eq!(seen, samples.iter().map(|s| s.t).collect::<Vec<_>>());
        assert_eq!(
            trace(l0, settings, 0, 0.1, 0.3, |_| Err("stop".into())).unwrap_err(),
            "stop"
        );
        let scene = scene();
        let weight = crate::mps::scene::ParticleScene::new(&scene, l0).fluid_mass() * scene.gravity;
        let mut fy = 0.0;
        for (k, s) in samples.iter().enumerate() {
            assert!(
                (s.t - (0.101 + k as f64 * SAMPLE)).abs() < 1e-9,
                "sample {k} at {} s",
                s.t
            );
            assert!(s.p_max >= s.p_mean && s.p_mean >= 0.0);
            assert!(s.kinetic_energy >= 0.0);
            fy += s.force.y / samples.len() as f64;
        }
        // The roll reaches 2 degrees by 0.3 s: the fluid's weight within 3 %.
        assert!(
            (-fy - weight).abs() < 0.03 * weight,
            "force {fy} N vs weight {weight} N"
        );
        assert!(trace(l0, settings, 0, 0.3, 0.1, |_| Ok(())).is_err());
        assert!(
            trace(l0, settings, 0, 0.0, 9.0, |_| Ok(()))
                .unwrap_err()
                .contains("within the record")
        );
    }
}
