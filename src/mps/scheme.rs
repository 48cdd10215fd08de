//! Pressure schemes: the baseline of Koshizuka & Oka, the improved combination and the smooth
//! one built on it. Every constant and choice lives here, each with the paper it comes from.

/// The selectable schemes, each a fixed bundle of [`SchemeOptions`] (the impact scheme's sound
/// speed follows the fill). The default is the smooth one: every accuracy check holds in it and
/// its wall pressure is quiet in time; impact peaks take the impact scheme.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PressureScheme {
    /// Koshizuka & Oka (1996) in the stabilised textbook form (Koshizuka, Shibata & Murotani
    /// 2018): density source with relaxation 0.2, Koshizuka et al. (1998) gradient. The
    /// published reference.
    Standard,
    /// The mixed source (Tanaka & Masunaga 2010) with velocity-scaled particle shifting on the
    /// compact kernel: the fastest scheme that holds every global check.
    Improved,
    /// The improved scheme made quiet for smooth wall-pressure histories ([`SchemeOptions::smooth`]).
    #[default]
    Smooth,
    /// The improved scheme for impact peaks ([`SchemeOptions::impact`]), its sound speed from
    /// the fill's depth ([`impact_sound_speed`]).
    Impact,
}

impl PressureScheme {
    /// Every scheme, in the order of its index.
    pub const ALL: [PressureScheme; 4] =
        [Self::Standard, Self::Improved, Self::Smooth, Self::Impact];

    /// The name a scene file and the study runner use.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Improved => "improved",
            Self::Smooth => "smooth",
            Self::Impact => "impact",
        }
    }

    /// The index of the FMU's `solver.scheme` enumeration.
    pub fn index(self) -> i32 {
        self as i32
    }

    /// One line on what the scheme is, for the FMU's enumeration.
    pub fn summary(self) -> &'static str {
        match self {
            Self::Standard => "Koshizuka & Oka (1996), textbook form",
            Self::Improved => "Mixed source, particle shifting",
            Self::Smooth => "Improved with kernel 2.6, pair collision, feedback time 0.02 s",
            Self::Impact => "Improved with kernel 2.4, pair collision, sound speed 8.4 sqrt(g h)",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    pub fn from_index(index: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.index() == index)
    }

    /// "\"standard\", \"improved\", ...", for error messages.
    pub fn name_list() -> String {
        let names: Vec<String> = Self::ALL
            .iter()
            .map(|s| format!("\"{}\"", s.name()))
            .collect();
        names.join(", ")
    }

    /// "0 (standard), 1 (improved), ... or 3 (impact)", for error messages.
    pub fn index_list() -> String {
        let items: Vec<String> = Self::ALL
            .iter()
            .map(|s| format!("{} ({})", s.index(), s.name()))
            .collect();
        let (last, rest) = items.split_last().expect("schemes");
        format!("{} or {last}", rest.join(", "))
    }
}

/// Kernel radius of the smooth scheme, in spacings (20 lattice neighbours).
pub const SMOOTH_KERNEL_RADIUS: f64 = 2.6;

/// Kernel radius of the impact scheme, in spacings: the smooth scheme's 20 lattice neighbours
/// with the outer ring (sqrt(5) l0) weighted less, which keeps impact peaks from spiking.
pub const IMPACT_KERNEL_RADIUS: f64 = 2.4;

/// The impact scheme's artificial sound speed in long-wave speeds sqrt(g h) of the fill. The
/// weakly compressible rule takes about ten times the flow's speed (Monaghan 1994), and the
/// speeds of sloshing are about sqrt(g h); the factor is the one validated on SPHERIC 10
/// (docs/validation.md#impact-pressures).
pub const IMPACT_SOUND_SPEED_PER_WAVE_SPEED: f64 = 8.4;

/// The impact scheme's sound speed for a fill of `depth` under `gravity` \[m/s\].
pub fn impact_sound_speed(gravity: f64, depth: f64) -> f64 {
    IMPACT_SOUND_SPEED_PER_WAVE_SPEED * (gravity * depth).sqrt()
}

/// Density feedback time of the smooth scheme \[s\]: 0.05 of the deviation at a 1 ms sub-step,
/// so that 1 ms and 10 ms communication steps give the same pressures.
pub const SMOOTH_FEEDBACK_TIME: f64 = 0.02;

/// Source term of the pressure Poisson equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SourceModel {
    /// gamma (n* - n0) / (n0 dt^2): density deviation only (Koshizuka & Oka 1996).
    Density { relaxation: Relaxation },
    /// -(div u*)/dt + gamma (n* - n0)/(n0 dt^2): velocity divergence with a weak density
    /// feedback (Tanaka & Masunaga 2010).
    Mixed { relaxation: Relaxation },
}

/// The share of the density deviation a source feeds back in one sub-step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Relaxation {
    /// The same share every sub-step (Tanaka & Masunaga 2010's fixed gamma). The deviation then
    /// decays over dt / share, a time that changes with the sub-step.
    PerSubStep(f64),
    /// A share dt / tau, so that the deviation decays over the fixed time tau \[s\] whatever the
    /// sub-step: an FMU stepped at 1 ms and at 10 ms then holds the same compression.
    TimeConstant(f64),
}

impl Relaxation {
    /// The share for a sub-step dt, at most the whole deviation.
    pub fn per_sub_step(self, dt: f64) -> f64 {
        match self {
            Relaxation::PerSubStep(share) => share,
            Relaxation::TimeConstant(tau) => (dt / tau).min(1.0),
        }
    }
}

/// All switches of a scheme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SchemeOptions {
    pub source: SourceModel,
    /// Particle shifting coefficient A (Lind et al. 2012, adapted to MPS; 0 disables it): the
    /// shift is -D grad C with D = min(A l0 |u - u_tank| dt, SHIFTING_MAX_DIFFUSION l0^2),
    /// velocity-scaled after Skillen et al. (2013) so that slow flows are hardly shifted (a
    /// constant D shortens the sloshing period). The cap keeps the shift of fast flows within
    /// the neighbour-list skin.
    pub shifting: f64,
    /// Fluid compressibility in the PPE diagonal [1/Pa] (textbook value for water 4.5e-10).
    pub compressibility: f64,
    /// Artificial sound speed c \[m/s\]: when set, the compressibility is 1 / (rho c^2) in place
    /// of `compressibility`. Either way the PPE carries it as the compressible continuity
    /// equation, (alpha / dt^2) (p - p_old) on the left (Lee, Park, Kim & Hwang 2011, CMAME
    /// 200: compressibility against impact spikes). The term matters once c dt is about l0: a
    /// sound speed ten times the flow speed lets an impact build its pressure over a few
    /// sub-steps instead of one.
    pub sound_speed: Option<f64>,
    /// Dynamic particle collision after the pressure correction (Jandaghian, Krimi, Zarrati &
    /// Shakibaeinia 2021, [`pair_collision`](super::pair_collision)); `None` disables it.
    pub pair_collision: Option<PairCollision>,
    /// Effective radius re of every operator, in spacings (one neighbour list): 2.1 reaches
    /// the 12 nearest lattice neighbours, 2.6 the 20 nearest, 3.1 the 28 nearest. A wider
    /// kernel averages each operator over more particles, so a disordered arrangement disturbs
    /// it less, at a higher cost per sub-step.
    pub kernel_radius: f64,
    /// The pressure correction accelerates a particle as the liquid it is under an artificial
    /// sound speed: compressed by e = alpha p, it is denser by (1 + e), and the kernel-sum
    /// gradient reads the compressed arrangement as (1 + kappa e) times the true gradient
    /// ([`compression_response`](super::kernel::LatticeConstants::compression_response)), so
    /// both are divided out; a wall particle's density target counts only its fluid neighbours'
    /// share of the compression, as the rigid wall does not compress. Without it a compressed
    /// column holds its weight with too small a pressure gradient.
    pub density_follows_compression: bool,
}

/// Parameters of the dynamic particle collision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairCollision {
    /// Pairs closer than `onset` l0 that approach lose a share of their normal relative
    /// velocity, growing from 0 at the onset to 1 at 0.5 l0 (the paper's onset is 1).
    pub onset: f64,
}

impl SchemeOptions {
    pub fn standard() -> Self {
        Self {
            source: SourceModel::Density {
                relaxation: Relaxation::PerSubStep(0.2),
            },
            shifting: 0.0,
            compressibility: 4.5e-10,
            sound_speed: None,
            pair_collision: None,
            kernel_radius: 2.1,
            density_follows_compression: false,
        }
    }

    pub fn improved() -> Self {
        Self {
            source: SourceModel::Mixed {
                relaxation: Relaxation::PerSubStep(0.05),
            },
            shifting: 8.0,
            ..Self::standard()
        }
    }

    /// The improved scheme with the wide kernel ([`SMOOTH_KERNEL_RADIUS`]), the pair collision
    /// at its published onset, a density feedback of fixed time ([`SMOOTH_FEEDBACK_TIME`]) and
    /// the density following a soft liquid's compression: a quiet wall pressure in smooth
    /// sloshing (docs/validation.md#pressure-noise). Not for impact peaks.
    pub fn smooth() -> Self {
        Self {
            pair_collision: Some(PairCollision { onset: 1.0 }),
            kernel_radius: SMOOTH_KERNEL_RADIUS,
            density_follows_compression: true,
            ..Self::improved()
        }
        .with_density_feedback_time(SMOOTH_FEEDBACK_TIME)
    }

    /// The impact scheme: the improved scheme with a kernel of [`IMPACT_KERNEL_RADIUS`], the
    /// pair collision at its published onset and the artificial `sound_speed` (for a fill of
    /// depth h, [`impact_sound_speed`]). Its soft liquid rings acoustically, so it is not for
    /// smooth pressure histories (docs/validation.md#impact-pressures).
    pub fn impact(sound_speed: f64) -> Self {
        Self {
            kernel_radius: IMPACT_KERNEL_RADIUS,
            pair_collision: Some(PairCollision { onset: 1.0 }),
            sound_speed: Some(sound_speed),
            ..Self::improved()
        }
    }

    /// The options of `scheme` for a fill of `depth` under `gravity` (only the impact scheme's
    /// sound speed depends on them).
    pub fn of(scheme: PressureScheme, gravity: f64, depth: f64) -> Self {
        match scheme {
            PressureScheme::Standard => Self::standard(),
            PressureScheme::Improved => Self::improved(),
            PressureScheme::Smooth => Self::smooth(),
            PressureScheme::Impact => Self::impact(impact_sound_speed(gravity, depth)),
        }
    }

    /// These options with the artificial sound speed a user sets, where 0 means the scheme's
    /// own; a negative value is kept for validation to refuse.
    pub fn with_sound_speed(self, sound_speed: f64) -> Self {
        Self {
            sound_speed: if sound_speed == 0.0 {
                self.sound_speed
            } else {
                Some(sound_speed)
            },
            ..self
        }
    }

    /// These options with the dynamic particle collision a user sets: its onset distance in
    /// spacings, where 0 means the scheme's own and [`NO_PAIR_COLLISION`] none; any other
    /// onset outside (0.5, 1] is kept for validation to refuse.
    pub fn with_pair_collision(self, onset: f64) -> Self {
        Self {
            pair_collision: if onset == 0.0 {
                self.pair_collision
            } else if onset == NO_PAIR_COLLISION {
                None
            } else {
                Some(PairCollision { onset })
            },
            ..self
        }
    }

    /// These options with the density feedback's time constant a user sets \[s\], where 0 means
    /// the scheme's own; a value that is not positive and finite is kept for validation to
    /// refuse.
    pub fn with_density_feedback_time(self, tau: f64) -> Self {
        if tau == 0.0 {
            return self;
        }
        self.with_relaxation(Relaxation::TimeConstant(tau))
    }

    /// These options with the density feedback's relaxation replaced, whatever the source.
    pub fn with_relaxation(mut self, relaxation: Relaxation) -> Self {
        match &mut self.source {
            SourceModel::Density { relaxation: r } | SourceModel::Mixed { relaxation: r } => {
                *r = relaxation
            }
        }
        self
    }

    /// The density feedback's relaxation, whatever the source.
    pub fn relaxation(&self) -> Relaxation {
        match self.source {
            SourceModel::Density { relaxation } | SourceModel::Mixed { relaxation } => relaxation,
        }
    }

    /// These options with the kernel radius a user sets, in spacings, where 0 means the
    /// scheme's own; a value outside [`KERNEL_RADIUS_RANGE`] is kept for validation to refuse.
    pub fn with_kernel_radius(self, kernel_radius: f64) -> Self {
        Self {
            kernel_radius: if kernel_radius == 0.0 {
                self.kernel_radius
            } else {
                kernel_radius
            },
            ..self
        }
    }

    /// The compressibility the PPE uses \[1/Pa\] for a fluid of this density.
    pub fn effective_compressibility(&self, density: f64) -> f64 {
        self.sound_speed
            .map_or(self.compressibility, |c| 1.0 / (density * c * c))
    }
}

/// A scheme as a user chooses it: one of the shipped schemes and overrides of its settings,
/// each 0 for the scheme's own (the FMU's `solver.*` parameters, a scene file's `[solver]`, the
/// study runner's variants).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SchemeChoice {
    pub scheme: PressureScheme,
    /// Kernel radius in spacings ([`SchemeOptions::with_kernel_radius`]).
    pub kernel_radius: f64,
    /// Pair-collision onset in spacings, [`NO_PAIR_COLLISION`] for none
    /// ([`SchemeOptions::with_pair_collision`]).
    pub pair_collision: f64,
    /// Artificial sound speed \[m/s\] ([`SchemeOptions::with_sound_speed`]).
    pub sound_speed: f64,
    /// Density feedback time \[s\] ([`SchemeOptions::with_density_feedback_time`]).
    pub density_feedback_time: f64,
}

impl SchemeChoice {
    /// The chosen scheme with its defaults.
    pub fn of(scheme: PressureScheme) -> Self {
        Self {
            scheme,
            ..Default::default()
        }
    }

    /// The options for a fill of `depth` under `gravity`.
    pub fn options(&self, gravity: f64, depth: f64) -> SchemeOptions {
        SchemeOptions::of(self.scheme, gravity, depth)
            .with_sound_speed(self.sound_speed)
            .with_pair_collision(self.pair_collision)
            .with_kernel_radius(self.kernel_radius)
            .with_density_feedback_time(self.density_feedback_time)
    }
}

/// The pair-collision onset a user sets for no collision at all (0 keeps the scheme's own).
pub const NO_PAIR_COLLISION: f64 = -1.0;

/// Kernel radii a scene may use, in spacings. At 2 the lattice ring at 2 spacings sits on the
/// kernel's edge with no weight, leaving 8 neighbours; above 3.1 the wall layer, which carries
/// pressure, reaches beyond the two dummy layers behind it
/// ([`DUMMY_LAYERS`](super::scene::DUMMY_LAYERS)). At 3.1 it misses one lattice neighbour at
/// 3 spacings, 0.2 % of its number density.
pub const KERNEL_RADIUS_RANGE: (f64, f64) = (2.1, 3.1);

/// Surface detection: the density test of Koshizuka & Oka (1996) confirmed by the
/// neighbour-asymmetry test of Khayyer, Gotoh & Shao (2009). A particle whose density is only
/// slightly low is surface only if its neighbours sit lopsidedly; interior particles of a
/// disordered bulk (low density, symmetric neighbours) keep their pressure unknown. A flat
/// surface particle of the lattice has a weighted centroid offset of 0.49 l0.
pub mod surface {
    /// n < BETA n0 makes a particle a surface candidate (2D value).
    pub const BETA: f64 = 0.97;
    /// n < BETA_SURE n0 is surface without a second test (clearly truncated neighbourhood).
    pub const BETA_SURE: f64 = 0.85;
    /// A candidate is confirmed when its kernel-weighted neighbour centroid is offset by more
    /// than this many spacings.
    pub const CENTROID_OFFSET: f64 = 0.2;
}

/// Density-source schemes respond to compression only, so the bulk compresses by about
/// g dt^2 / (gamma l0) next to a wall before its pressure holds the weight; the sub-step is
/// limited so that this stays below `MAX_COMPRESSION` (the surface test's margin is 3 %).
pub const MAX_COMPRESSION: f64 = 0.005;

/// Upper bound of the shifting diffusion coefficient, in l0^2 (see `SchemeOptions::shifting`).
pub const SHIFTING_MAX_DIFFUSION: f64 = 0.05;

/// Collision guard (Koshizuka, Shibata & Murotani 2018): approaching pairs closer than
/// `DISTANCE` l0 exchange an inelastic impulse with restitution `RESTITUTION`.
pub mod collision {
    pub const DISTANCE: f64 = 0.5;
    pub const RESTITUTION: f64 = 0.2;
}

/// Acceleration limit of the sub-step at the default Courant number, dt <= ACCELERATION_DT
/// sqrt(l0 / a) with a = g plus the tank's acceleration: with much longer sub-steps particles
/// next to the walls of a calm tank start to climb and the pressure breaks into oscillation.
pub const ACCELERATION_DT: f64 = 0.03;

/// The Courant number at which ACCELERATION_DT holds as is. The user's Courant number scales
/// both limits, so that `solver.courant` is the one knob of the sub-step: below this value
/// smaller and safer steps, above it larger and faster ones, until the scheme breaks (the
/// stability map, scripts/stability, shows where).
pub const REFERENCE_COURANT: f64 = 0.2;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pair_collision_of_zero_keeps_the_schemes_own_and_minus_one_removes_it() {
        let own = SchemeOptions {
            pair_collision: Some(PairCollision { onset: 1.0 }),
            ..SchemeOptions::improved()
        };
        assert_eq!(
            own.with_pair_collision(0.0).pair_collision,
            own.pair_collision
        );
        assert_eq!(
            own.with_pair_collision(NO_PAIR_COLLISION).pair_collision,
            None
        );
        assert_eq!(
            own.with_pair_collision(0.8).pair_collision,
            Some(PairCollision { onset: 0.8 })
        );
        // Nonsense stays for validation to refuse, not silently "none".
        assert_eq!(
            own.with_pair_collision(-0.5).pair_collision,
            Some(PairCollision { onset: -0.5 })
        );
    }

    #[test]
    fn a_relaxation_replaces_only_the_sources_feedback() {
        let impact = SchemeOptions::impact(8.0);
        let faster = impact.with_relaxation(Relaxation::PerSubStep(0.1));
        assert_eq!(
            faster,
            SchemeOptions {
                source: SourceModel::Mixed {
                    relaxation: Relaxation::PerSubStep(0.1),
                },
                ..impact
            }
        );
        assert_eq!(
            impact.with_density_feedback_time(0.02).relaxation(),
            Relaxation::TimeConstant(0.02)
        );
        assert_eq!(impact.with_density_feedback_time(0.0), impact);
    }

    #[test]
    fn the_smooth_scheme_is_the_improved_with_its_four_settings() {
        let smooth = SchemeOptions::smooth();
        assert_eq!(
            smooth,
            SchemeOptions {
                source: SchemeOptions::improved()
                    .with_density_feedback_time(SMOOTH_FEEDBACK_TIME)
                    .source,
                pair_collision: Some(PairCollision { onset: 1.0 }),
                kernel_radius: SMOOTH_KERNEL_RADIUS,
                density_follows_compression: true,
                ..SchemeOptions::improved()
            }
        );
        // Its own settings are what 0 keeps, as in the other schemes.
        assert_eq!(
            smooth
                .with_kernel_radius(0.0)
                .with_pair_collision(0.0)
                .with_density_feedback_time(0.0),
            smooth
        );
        assert_eq!(
            smooth.with_pair_collision(NO_PAIR_COLLISION).pair_collision,
            None
        );
    }

    #[test]
    fn schemes_round_trip_through_their_name_and_index() {
        for scheme in PressureScheme::ALL {
            assert_eq!(PressureScheme::from_name(scheme.name()), Some(scheme));
            assert_eq!(PressureScheme::from_index(scheme.index()), Some(scheme));
        }
        assert_eq!(PressureScheme::from_index(4), None);
        assert_eq!(
            PressureScheme::index_list(),
            "0 (standard), 1 (improved), 2 (smooth) or 3 (impact)"
        );
        assert_eq!(
            PressureScheme::name_list(),
            "\"standard\", \"improved\", \"smooth\", \"impact\""
        );
    }

    #[test]
    fn the_impact_scheme_takes_its_sound_speed_from_the_fill_and_keeps_overrides() {
        // SPHERIC 10's 93 mm fill: 8.4 sqrt(9.81 x 0.093) = 8.02 m/s.
        let own = SchemeOptions::of(PressureScheme::Impact, 9.81, 0.093);
        let c = own.sound_speed.expect("a sound speed");
        assert!((c - 8.4 * (9.81f64 * 0.093).sqrt()).abs() < 1e-12 && (c - 8.02).abs() < 0.01);
        assert_eq!(own, SchemeOptions::impact(c));
        assert_eq!(
            SchemeOptions {
                kernel_radius: IMPACT_KERNEL_RADIUS,
                pair_collision: Some(PairCollision { onset: 1.0 }),
                sound_speed: Some(c),
                ..SchemeOptions::improved()
            },
            own
        );
        // 0 keeps each of the scheme's own; anything else overrides it.
        assert_eq!(
            own.with_sound_speed(0.0)
                .with_kernel_radius(0.0)
                .with_pair_collision(0.0),
            own
        );
        let overridden = own
            .with_sound_speed(12.0)
            .with_kernel_radius(2.1)
            .with_pair_collision(NO_PAIR_COLLISION);
        assert_eq!(overridden.sound_speed, Some(12.0));
        assert_eq!(overridden.kernel_radius, 2.1);
        assert_eq!(overridden.pair_collision, None);
        // The other schemes do not depend on the fill.
        for scheme in [
            PressureScheme::Standard,
            PressureScheme::Improved,
            PressureScheme::Smooth,
        ] {
            assert_eq!(
                SchemeOptions::of(scheme, 9.81, 0.093),
                SchemeOptions::of(scheme, 1.0, 3.0)
            );
            assert_eq!(SchemeOptions::of(scheme, 9.81, 0.1).sound_speed, None);
        }
    }

    #[test]
    fn a_density_feedback_time_of_zero_keeps_the_schemes_own_share() {
        for own in [SchemeOptions::standard(), SchemeOptions::improved()] {
            assert_eq!(own.with_density_feedback_time(0.0), own);
            let timed = own.with_density_feedback_time(0.02);
            assert_eq!(timed.relaxation(), Relaxation::TimeConstant(0.02));
            assert_eq!(
                SchemeOptions {
                    source: own.source,
                    ..timed
                },
                own,
                "only the feedback changes"
            );
        }
    }

    #[test]
    fn a_time_constant_feeds_back_the_same_deviation_per_second_at_any_sub_step() {
        let tau = Relaxation::TimeConstant(0.02);
        for dt in [1e-4, 1e-3, 5e-3] {
            // share / dt is the feedback rate; it must not depend on dt.
            assert!((tau.per_sub_step(dt) / dt - 50.0).abs() < 1e-9);
        }
        assert_eq!(
            tau.per_sub_step(1.0),
            1.0,
            "never more than the whole deviation"
        );
        assert_eq!(Relaxation::PerSubStep(0.05).per_sub_step(1e-3), 0.05);
    }
}
