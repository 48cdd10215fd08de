//! Pressure schemes: the baseline of Koshizuka & Oka, the improved combination and the smooth
//! one built on it. Every constant and choice lives here, each with the paper it comes from.

/// The selectable schemes. The default is the smooth one: its wall pressure is smooth in time
/// and every accuracy check holds in it; impact peaks take the improved scheme.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PressureScheme {
    /// Koshizuka & Oka (1996) in the stabilised textbook form (Koshizuka, Shibata & Murotani 2018):
    /// PND source with relaxation 0.2, Koshizuka et al. (1998) gradient.
    Standard,
    /// The combination of published improvements that measures best on the validation cases.
    Improved,
    /// The improved scheme made quiet for smooth wall-pressure histories: a wider kernel, the
    /// pair collision and a density feedback of fixed time ([`SchemeOptions::smooth`]).
    #[default]
    Smooth,
}

impl PressureScheme {
    /// Every scheme, in the order of its index.
    pub const ALL: [PressureScheme; 3] = [Self::Standard, Self::Improved, Self::Smooth];

    /// The name a scene file and the study variants use.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Improved => "improved",
            Self::Smooth => "smooth",
        }
    }

    /// The index of the FMU's `solver.scheme` enumeration.
    pub fn index(self) -> i32 {
        match self {
            Self::Standard => 0,
            Self::Improved => 1,
            Self::Smooth => 2,
        }
    }

    /// One line on what the scheme is, for the FMU's enumeration.
    pub fn summary(self) -> &'static str {
        match self {
            Self::Standard => "Koshizuka & Oka (1996), textbook form",
            Self::Improved => "Mixed source, particle shifting",
            Self::Smooth => "Improved with kernel 2.6, pair collision, feedback time 0.02 s",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    pub fn from_index(index: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.index() == index)
    }

    /// "\"standard\", \"improved\", \"smooth\"", for error messages.
    pub fn name_list() -> String {
        let names: Vec<String> = Self::ALL
            .iter()
            .map(|s| format!("\"{}\"", s.name()))
            .collect();
        names.join(", ")
    }

    /// "0 (standard), 1 (improved) or 2 (smooth)", for error messages.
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

/// Kernel radius of the impact setting ([`SchemeOptions::impact`]), in spacings: the 20 lattice
/// neighbours of the smooth scheme, with the ring at sqrt(5) l0 weighted 0.07 (0.16 at 2.6 l0).
pub const IMPACT_KERNEL_RADIUS: f64 = 2.4;

/// The impact setting's artificial sound speed in long-wave speeds sqrt(g h) of the fill. The
/// weakly compressible rule takes about ten times the flow's speed (Monaghan 1994), and the
/// speeds of sloshing are about sqrt(g h); SPHERIC 10 was validated at 8 m/s for its 93 mm fill,
/// 8.4 sqrt(g h). The fill then compresses by g h / c^2 = 1.4 % at the bottom. At 7.5 m/s the
/// first impact at depth / 20 scatters as widely and the second comes out lower; at 7 m/s two
/// impact means fall more than one sd low (docs/validation.md#the-impact-setting).
pub const IMPACT_SOUND_SPEED_PER_WAVE_SPEED: f64 = 8.4;

/// The impact setting's sound speed for a fill of `depth` under `gravity` \[m/s\].
pub fn impact_sound_speed(gravity: f64, depth: f64) -> f64 {
    IMPACT_SOUND_SPEED_PER_WAVE_SPEED * (gravity * depth).sqrt()
}

/// Density feedback time of the smooth scheme \[s\]: 0.05 of the deviation at a 1 ms sub-step,
/// so that 1 ms and 10 ms communication steps give the same pressures.
pub const SMOOTH_FEEDBACK_TIME: f64 = 0.02;

/// How the pressure gradient is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GradientModel {
    /// (p_j - p_min) form, Koshizuka et al. (1998).
    Koshizuka,
    /// Antisymmetric pair forces (p_i + p_j), after Khayyer & Gotoh (2008) CMPS.
    Symmetric,
    /// (p_j - p_min) with the first-order correction matrix, Khayyer & Gotoh (2011).
    Corrected,
    /// (p_i + p_j - 2 p_min) form: every pair force repulsive, nearly equal and opposite, and
    /// the Koshizuka form on a full lattice ([`Operators::pressure_gradient_pair_sum`](super::operators::Operators::pressure_gradient_pair_sum)).
    PairSum,
    /// The least-squares gradient of LSMPS (Tamai & Koshizuka 2014,
    /// [`Operators::pressure_gradient_least_squares`](super::operators::Operators::pressure_gradient_least_squares)):
    /// exact for quadratic fields on any arrangement; with [`LaplacianModel::LeastSquares`] the
    /// pressure equation and the correction use one fit. Measured and not used: with it
    /// SPHERIC 10's impact means read 3-15 experimental sd high at h / 14, and one member of 8 stops
    /// with an unconverged pressure solve (docs/validation.md).
    LeastSquares,
}

/// The Laplacian of the pressure Poisson equation (the viscous term keeps the standard one).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LaplacianModel {
    /// (2D / (lambda n0)) sum_j (p_j - p_i) w (Koshizuka & Oka 1996).
    Koshizuka,
    /// The same sum with the pair weight (re / r)^3 of the higher-order Laplacian (HL, Khayyer
    /// & Gotoh 2010, Appl. Ocean Res. 32), normalised on the lattice
    /// ([`LatticeConstants::higher_order_lambda`](super::kernel::LatticeConstants::higher_order_lambda)).
    /// Measured and not used: pressure noise in smooth sloshing 14.8 % against 14.9 %, and
    /// SPHERIC 10's impact peaks within the members' scatter of the kernel Laplacian's
    /// (docs/validation.md).
    HigherOrder,
    /// The least-squares Laplacian of LSMPS (Tamai & Koshizuka 2014, [`super::lsmps`]): each
    /// row from a quadratic fit over the particle's pressure-carrying neighbours, exact for
    /// quadratic fields on any arrangement, also where the neighbourhood is cut by a wall or the
    /// surface. The matrix is not symmetric; it is solved by BiCGSTAB. The fit's own weight
    /// (1 - r / re)^2 replaces the kernel's; the gradient and the source keep theirs. Measured
    /// and not used: in the impact setting five of eight members strike at 3.2-10.6 times the
    /// experiment's mean on one of SPHERIC 10's impacts 2-4 at h / 14, where a cut
    /// neighbourhood's negative coefficients let the pressure overshoot (docs/validation.md),
    /// at 2.3 times the cost per sub-step.
    LeastSquares,
    /// The least-squares Laplacian where every coefficient of the fit is positive, the kernel sum
    /// elsewhere: each row an M-matrix row (positive weights, a diagonal that dominates), as the
    /// kernel sum's are, so the equation keeps its discrete maximum principle where the fit
    /// would break it (a cut neighbourhood at the surface, [`super::lsmps`]). Not symmetric.
    /// In the impact setting SPHERIC 10's impacts at h / 14 come out as the kernel sum's do,
    /// within 0.45 sd, every member within 2 sd (docs/validation.md); not the default.
    PositiveLeastSquares,
}

impl LaplacianModel {
    /// Whether the pressure matrix is symmetric (else it is solved by BiCGSTAB).
    pub fn is_symmetric(self) -> bool {
        matches!(self, Self::Koshizuka | Self::HigherOrder)
    }
}

/// Source term of the pressure Poisson equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SourceModel {
    /// gamma (n* - n0) / (n0 dt^2): density deviation only (Koshizuka & Oka 1996).
    Density { relaxation: Relaxation },
    /// -(div u*)/dt + gamma (n* - n0)/(n0 dt^2): velocity divergence with a weak density
    /// feedback (Tanaka & Masunaga 2010). With `corrected_divergence` the divergence carries the
    /// first-order correction matrix ([`Operators::divergence_corrected`](super::operators::Operators::divergence_corrected)),
    /// exact for any linear velocity field on any arrangement. Measured and not used: pressure
    /// noise in smooth sloshing 16.4 % against 15-16 % with the plain divergence
    /// (docs/validation.md): the noise is not the divergence model's first-order error.
    Mixed {
        relaxation: Relaxation,
        corrected_divergence: bool,
    },
    /// (1/n0)(Dn*/Dt)/dt with the kernel's derivative (higher-order source, HS: Khayyer &
    /// Gotoh 2009, Coastal Eng. J. 51) and a density feedback; with `error_compensation` also
    /// the error-compensating source (ECS, Khayyer & Gotoh 2011, J. Comput. Phys. 230), whose two
    /// terms scale with the error itself, |d| r/dt + |r dt| d/dt^2 (d the density deviation, r
    /// the rate), added to the `relaxation` feedback share d/dt^2. Measured and not used: pressure noise
    /// in smooth sloshing 49 % (47.5 % with ECS) against Mixed's 16 % (docs/validation.md).
    HigherOrder {
        relaxation: Relaxation,
        error_compensation: bool,
    },
}

/// The share of the density deviation a source feeds back in one sub-step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Relaxation {
    /// The same share every sub-step (Tanaka & Masunaga 2010's fixed gamma). The deviation then
    /// decays over dt / share, a time that changes with the sub-step: an FMU stepped at 1 ms and
    /// at 10 ms takes different sub-steps and holds a slightly different compression.
    PerSubStep(f64),
    /// A share dt / tau, so that the deviation decays over the fixed time tau \[s\] whatever the
    /// sub-step: the source becomes (-div u + deviation / tau) / dt, a velocity divergence that
    /// returns the density to n0 in tau. With the 2.6 l0 kernel and the pair collision, tau =
    /// 0.02 s (0.05 at a 1 ms sub-step) brings the 1 ms against 10 ms communication-step check
    /// from 3.67 to 2.77 % of hydrostatic; at 3.1 l0 it raises the pressure noise from 3.3 to
    /// 5.2 % (docs/validation.md#a-density-feedback-with-a-fixed-time-constant).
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

/// All switches of a scheme; the chart and stability scripts toggle them one at a time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SchemeOptions {
    pub gradient: GradientModel,
    pub laplacian: LaplacianModel,
    pub source: SourceModel,
    /// Particle shifting coefficient A (Lind et al. 2012, adapted to MPS; 0 disables it): the
    /// shift is -D grad C with D = min(A l0 |u - u_tank| dt, SHIFTING_MAX_DIFFUSION l0^2),
    /// velocity-scaled after Skillen et al. (2013) so that slow flows are hardly shifted (a
    /// constant D shortens the first sloshing period by 3-5 % at l0 = 0.01 m). The cap keeps the
    /// shift of fast flows within the neighbour-list skin (without it the dam break takes 50 %
    /// more sub-steps). With A = 8 the improved scheme's period error is -1.9 %, its calm-tank
    /// pressure error 1.2-2.3 % and its pressure noise in smooth sloshing 14 % (docs/validation.md).
    pub shifting: f64,
    /// Fluid compressibility in the PPE diagonal [1/Pa] (textbook value for water 4.5e-10).
    pub compressibility: f64,
    /// Artificial sound speed c \[m/s\]: when set, the compressibility is 1 / (rho c^2) in place
    /// of `compressibility`. Either way the PPE carries it as the compressible continuity
    /// equation, (alpha / dt^2) (p - p_old) on the left (Lee, Park, Kim & Hwang 2011, CMAME
    /// 200: compressibility against the impact spikes; Ikari, Khayyer & Gotoh 2015 for the
    /// pressure-rate form). The Laplacian's diagonal is about 13 / (rho l0^2); alpha / dt^2 is
    /// 1 / (rho c^2 dt^2), so the term matters once c dt is about l0: at water's own value
    /// (c = 1500 m/s) it is negligible, at a sound speed ten to thirty times the flow speed it
    /// lets an impact build its pressure over a few sub-steps instead of one.
    pub sound_speed: Option<f64>,
    /// Dynamic particle collision after the pressure correction (Jandaghian, Krimi, Zarrati &
    /// Shakibaeinia 2021, [`pair_collision`](super::pair_collision)); `None` disables it.
    pub pair_collision: Option<PairCollision>,
    /// Effective radius re of every operator, in spacings (one neighbour list): 2.1 reaches
    /// the 12 nearest lattice neighbours, 2.6 the 20 nearest, 3.1 the 28 nearest. The wider
    /// kernel averages each operator over more particles, so a disordered arrangement disturbs
    /// it less: in smooth sloshing at 0.01 m the pressure noise drops from 15 % to 3.7 % at 2.6
    /// and 3.3 % at 3.1 with the pair collision, for about 1.3 and 1.7-1.9 times the cost of a
    /// sub-step; it is not for impact peaks (docs/validation.md#pressure-noise).
    pub kernel_radius: f64,
    /// The pressure correction accelerates a particle as the liquid it is under an artificial
    /// sound speed: compressed by e = alpha p, it is denser by (1 + e), and the kernel-sum
    /// gradients read the compressed arrangement as (1 + kappa e) times the true gradient
    /// ([`compression_response`](super::kernel::LatticeConstants::compression_response); the
    /// corrected gradient normalises that away), so both are divided out. Without it a
    /// compressed column holds its weight with a pressure gradient too small by those factors.
    /// A wall particle's density target, too, counts only its fluid neighbours' share of the
    /// compression, as the rigid wall does not compress. At c = 10 m/s the 0.4 m calm tank then
    /// reads within 1.9 % of the compressed liquid's hydrostatic pressure, in the improved and
    /// the smooth scheme (without the option 3.8 % below it; without the wall share the smooth
    /// scheme 4.3 % below). Part of the smooth scheme, not of the
    /// impact setting: it raises SPHERIC 10's impacts 3-4 by about 1 sd
    /// (docs/validation.md#impact-pressures).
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
            gradient: GradientModel::Koshizuka,
            laplacian: LaplacianModel::Koshizuka,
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
            gradient: GradientModel::Koshizuka,
            laplacian: LaplacianModel::Koshizuka,
            source: SourceModel::Mixed {
                relaxation: Relaxation::PerSubStep(0.05),
                corrected_divergence: false,
            },
            shifting: 8.0,
            compressibility: 4.5e-10,
            sound_speed: None,
            pair_collision: None,
            kernel_radius: 2.1,
            density_follows_compression: false,
        }
    }

    /// The improved scheme with the wide kernel ([`SMOOTH_KERNEL_RADIUS`]), the pair collision
    /// at its published onset, a density feedback of fixed time ([`SMOOTH_FEEDBACK_TIME`]) and
    /// the density following a soft liquid's compression. Each piece is measured in
    /// docs/validation.md#pressure-noise: in smooth sloshing at 0.01 m the pressure noise is
    /// 3-4 % against the improved scheme's 15 %, for 1.3-1.4 times the cost of a sub-step.
    /// Not for impact peaks: with a sound speed SPHERIC 10's first impact comes out high.
    pub fn smooth() -> Self {
        Self {
            pair_collision: Some(PairCollision { onset: 1.0 }),
            kernel_radius: SMOOTH_KERNEL_RADIUS,
            density_follows_compression: true,
            ..Self::improved()
        }
        .with_density_feedback_time(SMOOTH_FEEDBACK_TIME)
    }

    /// The setting for impact peaks: the improved scheme with a kernel of
    /// [`IMPACT_KERNEL_RADIUS`], the pair collision at its published onset and the artificial
    /// `sound_speed` (about [`IMPACT_SOUND_SPEED_PER_WAVE_SPEED`] sqrt(g h) for a fill of depth
    /// h, [`impact_sound_speed`]). Its SPHERIC 10 ensembles put every impact's mean within
    /// 0.71 experimental sd of the experiment's at depth / 14 and / 20 (16 members each); its
    /// soft liquid rings (pressure noise 9.4 % in smooth sloshing at 0.01 m), so it is not for
    /// smooth pressure histories (docs/validation.md#the-impact-setting).
    pub fn impact(sound_speed: f64) -> Self {
        Self {
            kernel_radius: IMPACT_KERNEL_RADIUS,
            pair_collision: Some(PairCollision { onset: 1.0 }),
            sound_speed: Some(sound_speed),
            ..Self::improved()
        }
    }

    /// These options with the artificial sound speed a user sets, where 0 means none (water's
    /// own compressibility); a negative value is kept for validation to refuse.
    pub fn with_sound_speed(self, sound_speed: f64) -> Self {
        Self {
            sound_speed: (sound_speed != 0.0).then_some(sound_speed),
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
    /// the scheme's own (a fixed share per sub-step); a value that is not positive and finite
    /// is kept for validation to refuse.
    pub fn with_density_feedback_time(self, tau: f64) -> Self {
        if tau == 0.0 {
            return self;
        }
        self.with_relaxation(Relaxation::TimeConstant(tau))
    }

    /// These options with the density feedback's relaxation replaced, whatever the source.
    pub fn with_relaxation(mut self, relaxation: Relaxation) -> Self {
        match &mut self.source {
            SourceModel::Density { relaxation: r }
            | SourceModel::Mixed { relaxation: r, .. }
            | SourceModel::HigherOrder { relaxation: r, .. } => *r = relaxation,
        }
        self
    }

    /// The density feedback's relaxation, whatever the source.
    pub fn relaxation(&self) -> Relaxation {
        match self.source {
            SourceModel::Density { relaxation }
            | SourceModel::Mixed { relaxation, .. }
            | SourceModel::HigherOrder { relaxation, .. } => relaxation,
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

    pub fn of(scheme: PressureScheme) -> Self {
        match scheme {
            PressureScheme::Standard => Self::standard(),
            PressureScheme::Improved => Self::improved(),
            PressureScheme::Smooth => Self::smooth(),
        }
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
/// sqrt(l0 / a) with a = g plus the tank's acceleration. Measured on the calm tank: at
/// 0.14 sqrt(l0/g) particles next to the walls start to climb and the pressure breaks into
/// oscillation for both schemes; at 0.03 the tank stays calm for both (l0 = 0.01 m, 2 s).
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
                    corrected_divergence: false,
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
        assert_eq!(PressureScheme::from_index(3), None);
        assert_eq!(
            PressureScheme::index_list(),
            "0 (standard), 1 (improved) or 2 (smooth)"
        );
        assert_eq!(
            PressureScheme::name_list(),
            "\"standard\", \"improved\", \"smooth\""
        );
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
