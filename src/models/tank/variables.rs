//! MpsTank's variables, each declared once: name, value reference, unit, description and how
//! it is read and written. The model description, the README table and `get`/`set` come from
//! this list (`fmi2::table`).

use super::MpsTank;
use super::parameters::{MAX_THREADS, N_GAUGES, N_INTERNALS, N_PROFILE, N_SENSORS, TankModel};
use crate::fmi2::table::Declared;

/// A declaration of this model.
type D = Declared<MpsTank>;
use crate::modal;
use crate::mps::PressureScheme;
use crate::physics::{EnergyTerm, Quantity};
use crate::shallow;
use crate::tank::geometry::internals_text;
use crate::tank::{Internal, SectionShape};

/// Value reference of `motion.x`; `motion.z` and `motion.theta` follow it.
pub const VR_MOTION: u32 = 200;

/// A getter and setter of a Real field of the parameters.
macro_rules! parameter {
    ($($field:tt)+) => {
        (
            |m: &MpsTank, _| m.parameters.$($field)+,
            |m: &mut MpsTank, _, v| {
                m.parameters.$($field)+ = v;
                Ok(())
            },
        )
    };
}

/// A getter of a Real output the physics reads.
macro_rules! measured {
    ($quantity:expr) => {
        |m: &MpsTank, _| m.read($quantity)
    };
}

/// A getter of an Integer output the physics reads.
macro_rules! counted {
    ($quantity:expr) => {
        |m: &MpsTank, _| m.read($quantity).min(i32::MAX as f64) as i32
    };
}

pub fn declarations() -> Vec<D> {
    let mut v = scene_parameters();
    v.extend(solver_parameters());
    v.extend(reduced_model_parameters());
    v.extend(probe_parameters());
    v.extend(inputs());
    v.extend(outputs());
    v.extend(diagnostics());
    v.extend(energy_budget());
    v
}

fn scene_parameters() -> Vec<D> {
    vec![
        D::parameter(
            "tank.length",
            1,
            "m",
            "Inner tank length along x",
            parameter!(scene.tank_length),
        ),
        D::parameter(
            "tank.height",
            2,
            "m",
            "Inner tank height along z (closed roof)",
            parameter!(scene.tank_height),
        ),
        D::parameter(
            "tank.breadth",
            3,
            "m",
            "Out-of-plane breadth: forces and moments are for this breadth",
            parameter!(scene.tank_breadth),
        ),
        D::parameter(
            "fluid.depth",
            4,
            "m",
            "Fill depth",
            parameter!(scene.fluid_depth),
        ),
        D::parameter(
            "fluid.column_length",
            5,
            "m",
            "Fluid column length from the left wall (0 = whole tank; otherwise a dam break)",
            parameter!(scene.column_length),
        ),
        D::parameter(
            "fluid.density",
            6,
            "kg/m3",
            "Liquid density",
            parameter!(scene.density),
        ),
        D::parameter(
            "fluid.viscosity",
            7,
            "m2/s",
            "Kinematic viscosity",
            parameter!(scene.viscosity),
        ),
        D::parameter(
            "gravity",
            8,
            "m/s2",
            "Gravitational acceleration, along inertial -z",
            parameter!(scene.gravity),
        ),
        D::parameter(
            "pivot.x_from_centre",
            22,
            "m",
            "Rotation pivot's distance from the tank's centre line along x (0: centred)",
            parameter!(pivot_from_centre),
        ),
        D::parameter(
            "pivot.z",
            10,
            "m",
            "Rotation pivot's height above the tank bottom (negative: below it, as a ship's roll \
             axis)",
            parameter!(scene.pivot.y),
        ),
        D::string_parameter(
            "tank.shape",
            1,
            "Inner cross-section: rectangle; chamfered LOWER UPPER (45-degree chamfer legs, m; or \
             LX LZ UX UZ); polygon X Z, X Z, ... (spanning the box)",
            (
                |m: &MpsTank, _| m.parameters.scene.geometry.shape.to_string(),
                |m: &mut MpsTank, _, text| {
                    m.parameters.scene.geometry.shape =
                        SectionShape::parse(&text).map_err(|e| e.to_string())?;
                    Ok(())
                },
            ),
        ),
        D::string_parameter(
            "tank.internals",
            2,
            "Solids in the tank, ';' between them: baffle X1 Z1 X2 Z2 THICKNESS (m); obstacle X Z, \
             X Z, ... (particle model only)",
            (
                |m: &MpsTank, _| internals_text(&m.parameters.scene.geometry.internals),
                |m: &mut MpsTank, _, text| {
                    m.parameters.scene.geometry.internals =
                        Internal::parse_list(&text).map_err(|e| e.to_string())?;
                    Ok(())
                },
            ),
        ),
        D::parameter(
            "particle.spacing",
            11,
            "m",
            "Initial particle spacing l0",
            parameter!(spacing),
        ),
    ]
}

fn solver_parameters() -> Vec<D> {
    vec![
        D::integer_parameter(
            "solver.scheme",
            13,
            "Pressure scheme: 0 standard, 1 improved (fastest), 2 smooth (quiet wall pressure), \
             3 impact (impact peaks); README, Choosing the fidelity and the settings",
            (
                |m, _| m.parameters.scheme.scheme.index(),
                |m, _, v| {
                    m.parameters.scheme.scheme =
                        PressureScheme::from_index(v).ok_or_else(|| {
                            format!(
                                "solver.scheme must be {}, got {v}",
                                PressureScheme::index_list()
                            )
                        })?;
                    Ok(())
                },
            ),
        )
        .of_type("PressureScheme"),
        D::parameter(
            "solver.courant",
            12,
            "1",
            "Courant number of the sub-step: larger is faster, until the scheme breaks \
             (docs/stability.md)",
            parameter!(courant),
        )
        .with_range(0.01, 2.0),
        D::parameter(
            "solver.sound_speed",
            18,
            "m/s",
            "Artificial sound speed of the liquid (0: the scheme's own: water's compressibility, \
             in impact 8.4 sqrt(g h)); docs/validation.md#impact-pressures",
            parameter!(scheme.sound_speed),
        ),
        D::parameter(
            "solver.pair_collision",
            19,
            "1",
            "Dynamic pair collision onset in spacings, 1 as published (0: the scheme's own, on in \
             smooth and impact; -1: none)",
            parameter!(scheme.pair_collision),
        ),
        D::parameter(
            "solver.kernel_radius",
            20,
            "1",
            "Kernel radius in spacings, 2.1 to 3.1 (0: the scheme's own: 2.1 standard and \
             improved, 2.6 smooth, 2.4 impact)",
            parameter!(scheme.kernel_radius),
        ),
        D::parameter(
            "solver.density_feedback_time",
            21,
            "s",
            "Time over which the density feedback restores the rest density (0: the scheme's \
             own, 0.02 s in smooth, else a fixed share per sub-step)",
            parameter!(scheme.density_feedback_time),
        ),
        D::integer_parameter(
            "solver.threads",
            14,
            "Worker threads of this instance (0 = one per core); results are bit-identical for a \
             given count",
            (
                |m, _| m.parameters.threads,
                |m, _, v| {
                    if !(0..=MAX_THREADS).contains(&v) {
                        return Err(format!(
                            "solver.threads must be 0 (one per core) to {MAX_THREADS}, got {v}"
                        ));
                    }
                    m.parameters.threads = v;
                    Ok(())
                },
            ),
        ),
        D::integer_parameter(
            "solver.model",
            15,
            "Fidelity: 0 particles (MPS, violent flow), 1 linear (modal potential flow, smooth \
             sloshing), 2 shallow (shallow-water equations, bores in shallow fills)",
            (
                |m, _| m.parameters.model.index(),
                |m, _, v| {
                    m.parameters.model = TankModel::from_index(v).ok_or_else(|| {
                        format!(
                            "solver.model must be 0 (particles), 1 (linear) or 2 (shallow), got {v}"
                        )
                    })?;
                    Ok(())
                },
            ),
        )
        .of_type("TankModel"),
    ]
}

/// The settings of the linear and shallow-water models.
fn reduced_model_parameters() -> Vec<D> {
    vec![
        D::integer_parameter(
            "linear.modes",
            16,
            "Natural sloshing modes of the linear model",
            (
                |m, _| m.parameters.modes,
                |m, _, v| {
                    if !(1..=modal::MAX_MODES as i32).contains(&v) {
                        return Err(format!(
                            "linear.modes must be 1 to {}, got {v}",
                            modal::MAX_MODES
                        ));
                    }
                    m.parameters.modes = v;
                    Ok(())
                },
            ),
        ),
        D::parameter(
            "linear.damping",
            17,
            "1",
            "Modal damping ratio of the linear model; negative: the laminar boundary-layer \
             estimate for this tank (Keulegan 1959), walls and bottom",
            parameter!(damping),
        ),
        D::integer_parameter(
            "shallow.cells",
            23,
            "Cells along the tank of the shallow-water model",
            (
                |m, _| m.parameters.cells,
                |m, _, v| {
                    if !(2..=shallow::MAX_CELLS as i32).contains(&v) {
                        return Err(format!(
                            "shallow.cells must be 2 to {}, got {v}",
                            shallow::MAX_CELLS
                        ));
                    }
                    m.parameters.cells = v;
                    Ok(())
                },
            ),
        ),
        D::parameter(
            "shallow.friction",
            24,
            "m/s",
            "Friction coefficient c_f of the shallow-water model's wall shear c_f u; negative: \
             the laminar boundary layer of the first mode, sqrt(nu omega_1 / 2)",
            parameter!(friction),
        ),
        D::integer_parameter(
            "shallow.dispersion",
            25,
            "The shallow-water model's non-hydrostatic term: 1 the Green-Naghdi dispersive \
             correction (waves at their linear-theory speed to k h of about 1), 0 none (the \
             hydrostatic Saint-Venant equations)",
            (
                |m, _| m.parameters.dispersion,
                |m, _, v| {
                    if !(0..=1).contains(&v) {
                        return Err(format!("shallow.dispersion must be 0 or 1, got {v}"));
                    }
                    m.parameters.dispersion = v;
                    Ok(())
                },
            ),
        ),
    ]
}

fn probe_parameters() -> Vec<D> {
    vec![
        D::parameter(
            "sensor[k].x",
            100,
            "m",
            "Sensor position on a wall, tank frame x (-1: its default place for this tank, \
             README)",
            (
                |m, k| m.parameters.scene.sensors[k].x,
                |m, k, v| {
                    m.parameters.scene.sensors[k].x = v;
                    Ok(())
                },
            ),
        )
        .indexed(N_SENSORS, 2),
        D::parameter(
            "sensor[k].z",
            101,
            "m",
            "Sensor position on a wall, tank frame z (-1: its default place for this tank, \
             README)",
            (
                |m, k| m.parameters.scene.sensors[k].y,
                |m, k, v| {
                    m.parameters.scene.sensors[k].y = v;
                    Ok(())
                },
            ),
        )
        .indexed(N_SENSORS, 2),
        D::parameter(
            "sensor[k].size",
            130,
            "m",
            "Sensing face along the wall, centred on the point (a transducer's diameter); the \
             wall pressure is averaged over it. 0: one particle spacing",
            (
                |m, k| m.parameters.scene.sensor_sizes[k],
                |m, k, v| {
                    m.parameters.scene.sensor_sizes[k] = v;
                    Ok(())
                },
            ),
        )
        .indexed(N_SENSORS, 1),
        D::parameter(
            "gauge[k].x",
            120,
            "m",
            "Wave gauge position, tank frame x (-1: its default place for this tank, README)",
            (
                |m, k| m.parameters.scene.gauges[k],
                |m, k, v| {
                    m.parameters.scene.gauges[k] = v;
                    Ok(())
                },
            ),
        )
        .indexed(N_GAUGES, 1),
    ]
}

fn inputs() -> Vec<D> {
    vec![
        D::input(
            "motion.x",
            VR_MOTION,
            "m",
            "Displacement of the tank origin along inertial x (sway/surge)",
            (
                |m, _| m.input.value(0),
                |m, _, v| {
                    m.input.set(0, v);
                    Ok(())
                },
            ),
        ),
        D::input(
            "motion.z",
            VR_MOTION + 1,
            "m",
            "Displacement of the tank origin along inertial z (heave)",
            (
                |m, _| m.input.value(1),
                |m, _, v| {
                    m.input.set(1, v);
                    Ok(())
                },
            ),
        ),
        D::input(
            "motion.theta",
            VR_MOTION + 2,
            "rad",
            "Rotation about the pivot (roll/pitch), positive turns +x toward +z",
            (
                |m, _| m.input.value(2),
                |m, _, v| {
                    m.input.set(2, v);
                    Ok(())
                },
            ),
        ),
    ]
}

fn outputs() -> Vec<D> {
    vec![
        D::output(
            "sensor[k].p",
            300,
            "Pa",
            "Gauge pressure at the end of the step",
            |m, k| m.read(Quantity::SensorPressure(k)),
        )
        .indexed(N_SENSORS, 3),
        D::output(
            "sensor[k].p_max",
            301,
            "Pa",
            "Maximum pressure over the last communication step",
            |m, k| m.read(Quantity::SensorMax(k)),
        )
        .indexed(N_SENSORS, 3),
        D::output(
            "sensor[k].p_mean",
            302,
            "Pa",
            "Mean pressure over the last communication step",
            |m, k| m.read(Quantity::SensorMean(k)),
        )
        .indexed(N_SENSORS, 3),
        D::output(
            "force.x",
            330,
            "N",
            "Force of the fluid on the tank, tank frame x (mean over the step)",
            measured!(Quantity::ForceX),
        ),
        D::output(
            "force.z",
            331,
            "N",
            "Force of the fluid on the tank, tank frame z (mean over the step)",
            measured!(Quantity::ForceZ),
        ),
        D::output(
            "moment.y",
            332,
            "N.m",
            "Moment of the fluid on the tank about the pivot, positive as theta (mean over the \
             step)",
            measured!(Quantity::Moment),
        ),
        D::output(
            "internal[k].force_x",
            410,
            "N",
            "Force of the fluid on the k-th of tank.internals (a baffle's load), tank frame x, \
             mean over the step; part of force.x",
            |m, k| m.read(Quantity::InternalLoad(k, 0)),
        )
        .indexed(N_INTERNALS, 3),
        D::output(
            "internal[k].force_z",
            411,
            "N",
            "Force of the fluid on the k-th internal, tank frame z (mean over the step)",
            |m, k| m.read(Quantity::InternalLoad(k, 1)),
        )
        .indexed(N_INTERNALS, 3),
        D::output(
            "internal[k].moment_y",
            412,
            "N.m",
            "Moment of that force about the pivot, positive as theta (mean over the step)",
            |m, k| m.read(Quantity::InternalLoad(k, 2)),
        )
        .indexed(N_INTERNALS, 3),
        D::output(
            "gauge[k].elevation",
            340,
            "m",
            "Free-surface elevation above the tank bottom",
            |m, k| m.read(Quantity::GaugeElevation(k)),
        )
        .indexed(N_GAUGES, 1),
        D::output(
            "profile[k].elevation",
            370,
            "m",
            "Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the \
             surface profile",
            |m, k| m.read(Quantity::GaugeElevation(N_GAUGES + k)),
        )
        .indexed(N_PROFILE, 1),
        D::output(
            "frozen.force.x",
            390,
            "N",
            "force.x of the liquid as a rigid mass moving with the tank (mean over the step); \
             force.x minus it is the sloshing's",
            |m, _| m.frozen_liquid().0.x,
        ),
        D::output(
            "frozen.force.z",
            391,
            "N",
            "force.z of the liquid as a rigid mass moving with the tank (mean over the step): its \
             weight and inertia",
            |m, _| m.frozen_liquid().0.y,
        ),
        D::output(
            "frozen.moment.y",
            392,
            "N.m",
            "moment.y of the liquid as a rigid mass moving with the tank (mean over the step); \
             moment.y minus it is the sloshing's",
            |m, _| m.frozen_liquid().1,
        ),
        D::output(
            "linear.damping_ratio",
            362,
            "1",
            "Damping ratio of the linear model's first mode as used (the laminar estimate unless \
             linear.damping is set; 0 for particles, which damp by their dynamics)",
            measured!(Quantity::FirstModeDamping),
        ),
        D::output(
            "shallow.dispersion_error",
            363,
            "1",
            "How far the fill is from the shallow-water model's range: its first-mode frequency \
             (with shallow.dispersion as set) over linear theory's, less one (warned beyond \
             +-0.05)",
            |m, _| shallow::dispersion_error(&m.parameters.scene, m.parameters.dispersion == 1),
        ),
        D::output(
            "fluid.mass",
            360,
            "kg",
            "Fluid mass the model carries, for tank.breadth (density x filled area x breadth)",
            |m, _| m.physics.as_ref().map_or(0.0, |p| p.carried_fluid().mass),
        ),
        D::output(
            "wave.steepness",
            361,
            "1",
            "Run-up at the end walls times max(pi / tank.length, 1 / fluid.depth): linear \
             theory holds below 0.1 (docs/fidelity.md)",
            measured!(Quantity::Steepness),
        ),
    ]
}

fn diagnostics() -> Vec<D> {
    vec![
        D::output(
            "solver.max_courant",
            350,
            "1",
            "Largest Courant number in the last communication step",
            measured!(Quantity::MaxCourant),
        ),
        D::output(
            "solver.min_pair_distance",
            351,
            "1",
            "Smallest fluid pair distance over l0 in the last communication step (clustering if \
             far below 1)",
            measured!(Quantity::MinPairDistance),
        ),
        D::integer_output(
            "solver.fluid_particles",
            400,
            "Fluid particles inside the tank",
            counted!(Quantity::FluidParticles),
        ),
        D::integer_output(
            "solver.substeps",
            401,
            "Sub-steps taken in the last communication step",
            counted!(Quantity::Substeps),
        ),
        D::integer_output(
            "solver.ppe_iterations",
            402,
            "PCG iterations in the last communication step",
            counted!(Quantity::PpeIterations),
        ),
        D::integer_output(
            "solver.wall_contacts",
            403,
            "Fluid particles the wall guard put back inside the tank in the last step (0 in \
             calm flow; many: lower solver.courant)",
            counted!(Quantity::WallContacts),
        ),
        D::boolean_output("solver.healthy", 410, "False once a step failed", |m, _| {
            m.healthy
        }),
    ]
}

/// The particle model's energy budget (0 for the other models): the fluid's mechanical energy
/// and what each ingredient of a sub-step did to it over the step (src/mps/energy.rs).
fn energy_budget() -> Vec<D> {
    use EnergyTerm as E;
    vec![
        D::output(
            "energy.kinetic",
            430,
            "J",
            "Kinetic energy of the fluid at the end of the step, inertial frame, for \
             tank.breadth (particle model)",
            measured!(Quantity::Energy(E::Kinetic)),
        ),
        D::output(
            "energy.potential",
            431,
            "J",
            "Potential energy of the fluid above the inertial z = 0 at the end of the step \
             (particle model)",
            measured!(Quantity::Energy(E::Potential)),
        ),
        D::output(
            "energy.work[k]",
            432,
            "J",
            "Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity's \
             prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum \
             to the change (particles)",
            |m, k| m.read(Quantity::Energy(E::Work(k))),
        )
        .indexed(6, 1),
    ]
}
