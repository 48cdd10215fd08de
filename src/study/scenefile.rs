//! The scene file: tank, fluid, solver, motion, sensors, gauges and output options in TOML.

use super::motion::{HarmonicMotion, TableMotion};
use crate::mps::kinematics::TankMotion;
use crate::mps::scene::{ParticleScene, default_probes};
use crate::mps::scheme::SchemeChoice;
use crate::mps::{PressureScheme, SceneConfig, SolverSettings, Vec2};
use crate::tank::{Internal, SectionShape, TankGeometry};
use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

/// A problem with a scene file: what and where.
#[derive(Debug)]
pub struct StudyError(pub String);

impl fmt::Display for StudyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for StudyError {}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct File {
    tank: Tank,
    fluid: Fluid,
    #[serde(default)]
    solver: SolverSection,
    #[serde(default)]
    motion: MotionSection,
    /// Absent: the default probes of the tank (`default_probes`); an empty list: none.
    sensors: Option<Vec<Point>>,
    gauges: Option<Vec<f64>>,
    output: Output,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct Tank {
    length: f64,
    height: f64,
    #[serde(default = "one")]
    breadth: f64,
    /// Pivot [x, z] in the tank frame; default: bottom centre.
    pivot: Option<[f64; 2]>,
    /// The section, in the `tank.shape` grammar; default: the rectangle.
    #[serde(default)]
    shape: String,
    /// Baffles and obstacles, in the `tank.internals` grammar; default: none.
    #[serde(default)]
    internals: String,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct Fluid {
    depth: f64,
    #[serde(default)]
    column_length: f64,
    #[serde(default = "water_density")]
    density: f64,
    #[serde(default = "water_viscosity")]
    viscosity: f64,
    #[serde(default = "standard_gravity")]
    gravity: f64,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct SolverSection {
    #[serde(default = "default_spacing")]
    spacing: f64,
    #[serde(default = "default_scheme")]
    scheme: String,
    #[serde(default = "default_courant")]
    courant: f64,
    /// Artificial sound speed [m/s]; 0 or absent: water's own compressibility.
    #[serde(default)]
    sound_speed: f64,
    /// Onset of the dynamic particle collision in spacings; 0 or absent: the scheme's own;
    /// -1: none.
    #[serde(default)]
    pair_collision: f64,
    /// Kernel radius in spacings; 0 or absent: the scheme's own.
    #[serde(default)]
    kernel_radius: f64,
    /// Time constant of the density feedback [s]; 0 or absent: the scheme's own.
    #[serde(default)]
    density_feedback_time: f64,
}

impl Default for SolverSection {
    fn default() -> Self {
        Self {
            spacing: default_spacing(),
            scheme: default_scheme(),
            courant: default_courant(),
            sound_speed: 0.0,
            pair_collision: 0.0,
            kernel_radius: 0.0,
            density_feedback_time: 0.0,
        }
    }
}

#[derive(Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
struct MotionSection {
    /// "rest", "harmonic" or "csv".
    #[serde(default)]
    kind: Option<String>,
    #[serde(default)]
    x: f64,
    #[serde(default)]
    z: f64,
    #[serde(default)]
    theta: f64,
    period: Option<f64>,
    #[serde(default)]
    ramp: f64,
    /// CSV with columns t, x, z, theta (header line allowed), relative to the scene file.
    file: Option<String>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct Point {
    x: f64,
    z: f64,
    /// Face size along the wall [m]; absent or 0: one particle spacing.
    #[serde(default)]
    size: f64,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct Output {
    duration: f64,
    #[serde(default = "default_interval")]
    interval: f64,
    #[serde(default = "default_directory")]
    directory: String,
    /// Particle frame interval \[s\]; 0 writes none.
    #[serde(default)]
    frames: f64,
    #[serde(default = "yes")]
    vtk: bool,
    #[serde(default)]
    csv_frames: bool,
}

fn one() -> f64 {
    1.0
}
fn yes() -> bool {
    true
}
fn water_density() -> f64 {
    1000.0
}
fn water_viscosity() -> f64 {
    1.0e-6
}
fn standard_gravity() -> f64 {
    9.81
}
fn default_spacing() -> f64 {
    0.01
}
fn default_scheme() -> String {
    PressureScheme::default().name().into()
}
fn default_courant() -> f64 {
    0.2
}
fn default_interval() -> f64 {
    0.01
}
fn default_directory() -> String {
    "out/run".into()
}

/// A parsed, checked study.
pub struct Study {
    pub scene: SceneConfig,
    pub settings: SolverSettings,
    pub motion: Box<dyn TankMotion + Send + Sync>,
    pub duration: f64,
    pub interval: f64,
    pub directory: PathBuf,
    pub frame_interval: f64,
    pub vtk: bool,
    pub csv_frames: bool,
}

impl Study {
    /// Reads and checks a scene file; relative paths in it are relative to the file.
    pub fn load(path: &Path) -> Result<Self, StudyError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| StudyError(format!("{}: {e}", path.display())))?;
        Self::parse(&text, path.parent().unwrap_or(Path::new(".")))
    }

    pub fn parse(text: &str, base: &Path) -> Result<Self, StudyError> {
        let f: File = toml::from_str(text).map_err(|e| StudyError(format!("scene file: {e}")))?;
        let geometry = TankGeometry {
            shape: SectionShape::parse(&f.tank.shape)
                .map_err(|e| StudyError(format!("scene file: {e}")))?,
            internals: Internal::parse_list(&f.tank.internals)
                .map_err(|e| StudyError(format!("scene file: {e}")))?,
        };
        let mut scene = SceneConfig {
            tank_length: f.tank.length,
            tank_height: f.tank.height,
            tank_breadth: f.tank.breadth,
            fluid_depth: f.fluid.depth,
            column_length: f.fluid.column_length,
            density: f.fluid.density,
            viscosity: f.fluid.viscosity,
            gravity: f.fluid.gravity,
            pivot: f
                .tank
                .pivot
                .map_or(Vec2::new(f.tank.length / 2.0, 0.0), |p| {
                    Vec2::new(p[0], p[1])
                }),
            sensors: match &f.sensors {
                Some(points) => points.iter().map(|p| Vec2::new(p.x, p.z)).collect(),
                None => default_probes::sensors(f.tank.length, f.tank.height),
            },
            sensor_sizes: f.sensors.iter().flatten().map(|p| p.size).collect(),
            sensor_breadth: Vec::new(),
            sensor_face: Default::default(),
            gauges: f
                .gauges
                .clone()
                .unwrap_or_else(|| default_probes::gauges(f.tank.length)),
            gauge_breadth: Vec::new(),
            geometry,
        };
        if f.sensors.is_none() {
            scene.sensors = scene.sensors.iter().map(|p| scene.onto_wall(*p)).collect();
        }
        ParticleScene::new(&scene, f.solver.spacing)
            .validate()
            .map_err(|e| StudyError(format!("scene file: {e}")))?;
        let scheme = PressureScheme::from_name(&f.solver.scheme).ok_or_else(|| {
            StudyError(format!(
                "solver.scheme must be one of {}, got \"{}\"",
                PressureScheme::name_list(),
                f.solver.scheme
            ))
        })?;
        let settings = SolverSettings {
            spacing: f.solver.spacing,
            scheme: SchemeChoice {
                scheme,
                kernel_radius: f.solver.kernel_radius,
                pair_collision: f.solver.pair_collision,
                sound_speed: f.solver.sound_speed,
                density_feedback_time: f.solver.density_feedback_time,
            }
            .options(scene.gravity, scene.fluid_depth),
            courant: f.solver.courant,
            ..Default::default()
        };
        let m = &f.motion;
        let motion: Box<dyn TankMotion + Send + Sync> = match m.kind.as_deref().unwrap_or("rest") {
            "rest" => Box::new(crate::mps::kinematics::AtRest),
            "harmonic" => {
                let period = m.period.filter(|p| *p > 0.0).ok_or_else(|| {
                    StudyError("motion.period must be > 0 for a harmonic motion".into())
                })?;
                Box::new(HarmonicMotion::new([m.x, m.z, m.theta], period, m.ramp))
            }
            "csv" => {
                let file = m.file.as_ref().ok_or_else(|| {
                    StudyError("motion.file is required for kind = \"csv\"".into())
                })?;
                let p = base.join(file);
                let text = std::fs::read_to_string(&p)
                    .map_err(|e| StudyError(format!("{}: {e}", p.display())))?;
                Box::new(
                    TableMotion::from_csv(&text)
                        .map_err(|e| StudyError(format!("{}: {e}", p.display())))?,
                )
            }
            other => {
                return Err(StudyError(format!(
                    "motion.kind must be \"rest\", \"harmonic\" or \"csv\", got \"{other}\""
                )));
            }
        };
        let o = &f.output;
        if !(o.duration > 0.0 && o.interval > 0.0 && o.frames >= 0.0) {
            return Err(StudyError(
                "output.duration and output.interval must be > 0, output.frames >= 0".into(),
            ));
        }
        Ok(Self {
            scene,
            settings,
            motion,
            duration: o.duration,
            interval: o.interval,
            directory: PathBuf::from(&o.directory),
            frame_interval: o.frames,
            vtk: o.vtk,
            csv_frames: o.csv_frames,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::SchemeOptions;

    #[test]
    fn every_example_scene_file_loads_and_builds() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
        let mut scenes = 0;
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            // Scene files have a [tank] table; the sweep definitions beside them do not.
            if path.extension().is_some_and(|e| e == "toml") && text.contains("[tank]") {
                let study =
                    Study::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                crate::mps::Solver::new(study.scene, study.settings)
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                scenes += 1;
            }
        }
        assert!(scenes >= 5, "{scenes} scene files");
    }

    const SCENE: &str = r#"
        [tank]
        length = 1.0
        height = 0.6
        [fluid]
        depth = 0.3
        [solver]
        spacing = 0.02
        [motion]
        kind = "harmonic"
        x = 0.02
        period = 1.2
        [[sensors]]
        x = 0.0
        z = 0.1
        size = 0.005
        [output]
        duration = 1.0
    "#;

    #[test]
    fn parses_a_scene() {
        let s = Study::parse(SCENE, Path::new(".")).unwrap();
        assert_eq!(s.scene.sensors.len(), 1);
        assert_eq!(s.scene.sensor_sizes, vec![0.005]);
        assert_eq!(s.scene.pivot, Vec2::new(0.5, 0.0));
        let k = s.motion.kinematics(0.3);
        assert!((k.pose.x - 0.02).abs() < 1e-12);
    }

    #[test]
    fn probes_not_given_follow_the_tank() {
        let small = SCENE
            .replace("length = 1.0", "length = 0.6")
            .replace("height = 0.6", "height = 0.4")
            .replace(
                "[[sensors]]\n        x = 0.0\n        z = 0.1\n        size = 0.005\n",
                "",
            );
        let s = Study::parse(&small, Path::new(".")).unwrap();
        assert_eq!(s.scene.sensors.len(), default_probes::SENSORS);
        assert!((s.scene.sensors[7] - Vec2::new(0.6, 0.3)).norm() < 1e-12);
        assert!((s.scene.gauges[3] - 0.57).abs() < 1e-12);
        // A probe placed outside the tank is refused, by name.
        let outside = SCENE.replace("z = 0.1", "z = 0.7");
        let e = Study::parse(&outside, Path::new(".")).err().unwrap().0;
        assert!(e.contains("sensor[1]"), "{e}");
    }

    #[test]
    fn errors_say_what_is_wrong() {
        let bad = SCENE.replace("depth = 0.3", "depth = 3.0");
        assert!(
            Study::parse(&bad, Path::new("."))
                .err()
                .unwrap()
                .0
                .contains("fluid.depth")
        );
        let typo = SCENE.replace("period = 1.2", "perod = 1.2");
        assert!(
            Study::parse(&typo, Path::new("."))
                .err()
                .unwrap()
                .0
                .contains("perod")
        );
        let scheme = SCENE.replace(
            "spacing = 0.02",
            "spacing = 0.02\n        scheme = \"quiet\"",
        );
        let message = Study::parse(&scheme, Path::new(".")).err().unwrap().0;
        assert!(
            message.contains("\"smooth\"") && message.contains("quiet"),
            "{message}"
        );
    }

    #[test]
    fn every_scheme_is_named() {
        for scheme in PressureScheme::ALL {
            let text = SCENE.replace(
                "spacing = 0.02",
                &format!("spacing = 0.02\n        scheme = \"{}\"", scheme.name()),
            );
            let s = Study::parse(&text, Path::new(".")).unwrap();
            let (g, h) = (s.scene.gravity, s.scene.fluid_depth);
            assert_eq!(s.settings.scheme, SchemeOptions::of(scheme, g, h));
        }
    }
}
