//! The raw FMI 2.0 ABI of the built library (libloading), driven through the bad cases: each
//! returns the right status and a log line, none crashes. Also rollback bit-for-bit, a
//! serialized state restored into a fresh instance, and instances stepped on two threads.

use libloading::{Library, Symbol};
use mps_tank::fmi2::types::{Fmi2CallbackFunctions, Fmi2Component, Fmi2FmuState};
use mps_tank::models::tank::GUID;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

const OK: c_int = 0;
const ERROR: c_int = 3;
const VR_DEPTH: u32 = 4;
const VR_MOTION_X: u32 = 200;
const VR_FORCE_X: u32 = 330;
const VR_SCHEME: u32 = 13;
const VR_THREADS: u32 = 14;
const VR_SOUND_SPEED: u32 = 18;
/// `solver.scheme`'s indices of the improved and the smooth (default) scheme.
const IMPROVED: c_int = 1;
const SMOOTH: c_int = 2;
const IMPACT: c_int = 3;

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Fmi2CallbackFunctions,
    c_int,
    c_int,
) -> Fmi2Component;
type Simple = unsafe extern "C" fn(Fmi2Component) -> c_int;
type Setup = unsafe extern "C" fn(Fmi2Component, c_int, f64, f64, c_int, f64) -> c_int;
type DoStep = unsafe extern "C" fn(Fmi2Component, f64, f64, c_int) -> c_int;
type GetReal = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> c_int;
type SetReal = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const f64) -> c_int;
type SetInteger = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int) -> c_int;
type GetInteger = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut c_int) -> c_int;
type GetState = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> c_int;
type SetState = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> c_int;
type StateSize = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> c_int;
type Serialize = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut c_char, usize) -> c_int;
type Deserialize =
    unsafe extern "C" fn(Fmi2Component, *const c_char, usize, *mut Fmi2FmuState) -> c_int;
type Free = unsafe extern "C" fn(Fmi2Component);

/// The host logger, declared with the fixed arguments our FMU passes ("%s" plus one string);
/// the FMU calls it through the variadic fmi2CallbackLogger type, which on x86-64 SysV passes
/// these arguments in the same registers.
unsafe extern "C" fn log_sink(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    _fmt: *const c_char,
    msg: *const c_char,
) {
    let sink = unsafe { &*(env as *const Mutex<Vec<String>>) };
    let (c, m) = unsafe {
        (
            CStr::from_ptr(category).to_string_lossy(),
            CStr::from_ptr(msg).to_string_lossy(),
        )
    };
    sink.lock().unwrap().push(format!("[{status}] {c}: {m}"));
}

struct Fmu {
    lib: Library,
}

impl Fmu {
    fn load() -> Self {
        let exe = std::env::current_exe().unwrap();
        let dir = exe.parent().and_then(|d| d.parent()).unwrap();
        let path = dir.join("libmps_tank.so");
        let lib =
            unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self { lib }
    }

    fn sym<T>(&self, name: &str) -> Symbol<'_, T> {
        unsafe { self.lib.get(name.as_bytes()) }.unwrap_or_else(|e| panic!("{name}: {e}"))
    }
}

/// Callback struct whose environment is a log sink.
fn callbacks(sink: &Mutex<Vec<String>>) -> Box<Fmi2CallbackFunctions> {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                ...
            ),
        >(log_sink)
    };
    Box::new(Fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const _ as *mut c_void,
    })
}

fn instantiate(fmu: &Fmu, cb: &Fmi2CallbackFunctions, guid: &str) -> Fmi2Component {
    let (name, guid) = (CString::new("tank").unwrap(), CString::new(guid).unwrap());
    unsafe {
        fmu.sym::<Instantiate>("fmi2Instantiate")(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            cb,
            0,
            0,
        )
    }
}

fn initialised(fmu: &Fmu, cb: &Fmi2CallbackFunctions) -> Fmi2Component {
    initialised_with(fmu, cb, &[])
}

/// An instance initialised with the given Integer parameters (value reference, value).
fn initialised_with(
    fmu: &Fmu,
    cb: &Fmi2CallbackFunctions,
    parameters: &[(u32, c_int)],
) -> Fmi2Component {
    let c = instantiate(fmu, cb, GUID);
    assert!(!c.is_null());
    unsafe {
        for (vr, value) in parameters {
            assert_eq!(fmu.sym::<SetInteger>("fmi2SetInteger")(c, vr, 1, value), OK);
        }
        assert_eq!(
            fmu.sym::<Setup>("fmi2SetupExperiment")(c, 0, 0.0, 0.0, 0, 0.0),
            OK
        );
        assert_eq!(fmu.sym::<Simple>("fmi2EnterInitializationMode")(c), OK);
        assert_eq!(fmu.sym::<Simple>("fmi2ExitInitializationMode")(c), OK);
    }
    c
}

/// Steps from t0 with a sway input and returns all Real outputs, bit for bit.
fn run(fmu: &Fmu, c: Fmi2Component, t0: f64, steps: usize) -> Vec<u64> {
    let vrs: Vec<u32> = (300..324).chain(330..333).chain(340..344).collect();
    let mut out = vec![0.0; vrs.len()];
    let mut bits = Vec::new();
    for k in 0..steps {
        let t = t0 + k as f64 * 0.02;
        let x = 0.01 * (6.0 * t).sin();
        unsafe {
            assert_eq!(
                fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_MOTION_X, 1, &x),
                OK
            );
            assert_eq!(fmu.sym::<DoStep>("fmi2DoStep")(c, t, 0.02, 1), OK);
            assert_eq!(
                fmu.sym::<GetReal>("fmi2GetReal")(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                OK
            );
        }
        bits.extend(out.iter().map(|v| v.to_bits()));
    }
    bits
}

fn logged(sink: &Mutex<Vec<String>>, needle: &str) -> bool {
    sink.lock().unwrap().iter().any(|l| l.contains(needle))
}

#[test]
fn bad_calls_return_error_and_log_why() {
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);

    assert!(instantiate(&fmu, &cb, "{not-the-guid}").is_null());
    assert!(logged(&sink, "GUID"));

    let c = instantiate(&fmu, &cb, GUID);
    assert!(!c.is_null());
    unsafe {
        // Wrong state: a step before initialisation.
        assert_eq!(fmu.sym::<DoStep>("fmi2DoStep")(c, 0.0, 0.01, 1), ERROR);
        assert!(logged(&sink, "not allowed in state Instantiated"));
        // Unknown value reference, output set, NULL arrays.
        let mut v = 0.0;
        assert_eq!(
            fmu.sym::<GetReal>("fmi2GetReal")(c, &9999, 1, &mut v),
            ERROR
        );
        assert_eq!(
            fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_FORCE_X, 1, &1.0),
            ERROR
        );
        assert!(logged(&sink, "is an output"));
        assert_eq!(
            fmu.sym::<SetReal>("fmi2SetReal")(c, std::ptr::null(), 1, &1.0),
            ERROR
        );
        assert!(logged(&sink, "NULL array"));
        // Non-finite input.
        assert_eq!(
            fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_MOTION_X, 1, &f64::NAN),
            ERROR
        );
        assert!(logged(&sink, "non-finite"));
        // A thread count out of range is refused and named; a good one is taken.
        let set_integer = fmu.sym::<SetInteger>("fmi2SetInteger");
        assert_eq!(set_integer(c, &VR_THREADS, 1, &-1), ERROR);
        assert!(
            logged(&sink, "solver.threads"),
            "{:?}",
            sink.lock().unwrap()
        );
        assert_eq!(set_integer(c, &VR_THREADS, 1, &1), OK);
        // So is a scheme that does not exist; the smooth scheme is taken.
        assert_eq!(set_integer(c, &VR_SCHEME, 1, &4), ERROR);
        assert!(logged(&sink, "3 (impact)"), "{:?}", sink.lock().unwrap());
        assert_eq!(set_integer(c, &VR_SCHEME, 1, &SMOOTH), OK);
        // A bad parameter is reported at ExitInitializationMode, naming the parameter.
        assert_eq!(fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_DEPTH, 1, &5.0), OK);
        assert_eq!(
            fmu.sym::<Setup>("fmi2SetupExperiment")(c, 0, 0.0, 0.0, 0, 0.0),
            OK
        );
        assert_eq!(fmu.sym::<Simple>("fmi2EnterInitializationMode")(c), OK);
        assert_eq!(fmu.sym::<Simple>("fmi2ExitInitializationMode")(c), ERROR);
        assert!(logged(&sink, "fluid.depth"));
        // A null component is an error, not a crash.
        assert_eq!(
            fmu.sym::<DoStep>("fmi2DoStep")(std::ptr::null_mut(), 0.0, 0.01, 1),
            ERROR
        );
        fmu.sym::<Free>("fmi2FreeInstance")(c);
    }
}

#[test]
fn rollback_and_serialized_state_reproduce_a_step_bit_for_bit() {
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);
    let c = initialised(&fmu, &cb);
    run(&fmu, c, 0.0, 5);
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmu.sym::<GetState>("fmi2GetFMUstate")(c, &mut state), OK);
    }
    let reference = run(&fmu, c, 0.1, 5);
    unsafe {
        assert_eq!(fmu.sym::<SetState>("fmi2SetFMUstate")(c, state), OK);
    }
    assert_eq!(run(&fmu, c, 0.1, 5), reference, "rollback");

    // Serialize, then restore into a fresh instance.
    let mut size = 0usize;
    let bytes = unsafe {
        assert_eq!(
            fmu.sym::<StateSize>("fmi2SerializedFMUstateSize")(c, state, &mut size),
            OK
        );
        let mut buf = vec![0 as c_char; size];
        assert_eq!(
            fmu.sym::<Serialize>("fmi2SerializeFMUstate")(c, state, buf.as_mut_ptr(), size),
            OK
        );
        buf
    };
    let fresh = initialised(&fmu, &cb);
    let mut restored: Fmi2FmuState = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmu.sym::<Deserialize>("fmi2DeSerializeFMUstate")(
                fresh,
                bytes.as_ptr(),
                size,
                &mut restored
            ),
            OK
        );
        assert_eq!(fmu.sym::<SetState>("fmi2SetFMUstate")(fresh, restored), OK);
        // Garbage bytes are refused.
        let mut junk: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            fmu.sym::<Deserialize>("fmi2DeSerializeFMUstate")(fresh, bytes.as_ptr(), 3, &mut junk),
            ERROR
        );
    }
    assert_eq!(
        run(&fmu, fresh, 0.1, 5),
        reference,
        "deserialized into a fresh instance"
    );
    unsafe {
        type FreeState = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> c_int;
        assert_eq!(fmu.sym::<FreeState>("fmi2FreeFMUstate")(c, &mut state), OK);
        assert_eq!(
            fmu.sym::<FreeState>("fmi2FreeFMUstate")(fresh, &mut restored),
            OK
        );
        assert!(state.is_null());
        fmu.sym::<Free>("fmi2FreeInstance")(c);
        fmu.sym::<Free>("fmi2FreeInstance")(fresh);
    }
}

#[test]
fn instances_on_two_threads_do_not_interfere() {
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);
    let reference = {
        let c = initialised(&fmu, &cb);
        let r = run(&fmu, c, 0.0, 10);
        unsafe { fmu.sym::<Free>("fmi2FreeInstance")(c) };
        r
    };
    struct Ptr(Fmi2Component);
    unsafe impl Send for Ptr {}
    let a = Ptr(initialised(&fmu, &cb));
    let b = Ptr(initialised(&fmu, &cb));
    let (ra, rb) = std::thread::scope(|s| {
        let fa = &fmu;
        let ha = s.spawn(move || {
            let a = a;
            run(fa, a.0, 0.0, 10)
        });
        let hb = s.spawn(move || {
            let b = b;
            run(fa, b.0, 0.0, 10)
        });
        (ha.join().unwrap(), hb.join().unwrap())
    });
    assert_eq!(ra, reference);
    assert_eq!(rb, reference);
}

/// Runs 1 s of sinusoidal sway at communication step h (with or without input derivatives) and
/// returns 0.1 s window means of sensor[1].p_mean and of force.x, and the mean over 10 ms windows
/// of the window maximum of sensor[1].p_max.
fn sway_at_step(
    fmu: &Fmu,
    cb: &Fmi2CallbackFunctions,
    h: f64,
    with_derivatives: bool,
    parameters: &[(u32, c_int)],
) -> (Vec<f64>, Vec<f64>, f64) {
    type SetDer =
        unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const c_int, *const f64) -> c_int;
    let c = initialised_with(fmu, cb, parameters);
    let (amp, w) = (0.01, 2.0 * std::f64::consts::PI / 1.2);
    let steps = (1.0 / h).round() as usize;
    let per_window = (0.1 / h).round() as usize;
    let per_peak = (0.01 / h).round() as usize;
    let (mut p, mut f, mut peaks) = (vec![0.0; 10], vec![0.0; 10], vec![0.0f64; 100]);
    let vrs = [302u32, 330, 301];
    let mut out = [0.0; 3];
    for k in 0..steps {
        let t = k as f64 * h;
        let x = amp * (w * t).sin();
        unsafe {
            assert_eq!(
                fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_MOTION_X, 1, &x),
                OK
            );
            if with_derivatives {
                let (v, a) = (amp * w * (w * t).cos(), -amp * w * w * (w * t).sin());
                let vr = [VR_MOTION_X, VR_MOTION_X];
                assert_eq!(
                    fmu.sym::<SetDer>("fmi2SetRealInputDerivatives")(
                        c,
                        vr.as_ptr(),
                        2,
                        [1, 2].as_ptr(),
                        [v, a].as_ptr()
                    ),
                    OK
                );
            }
            assert_eq!(fmu.sym::<DoStep>("fmi2DoStep")(c, t, h, 1), OK);
            assert_eq!(
                fmu.sym::<GetReal>("fmi2GetReal")(c, vrs.as_ptr(), 3, out.as_mut_ptr()),
                OK
            );
        }
        p[k / per_window] += out[0] / per_window as f64;
        f[k / per_window] += out[1] / per_window as f64;
        peaks[k / per_peak] = peaks[k / per_peak].max(out[2]);
    }
    unsafe { fmu.sym::<Free>("fmi2FreeInstance")(c) };
    (p, f, peaks.iter().sum::<f64>() / peaks.len() as f64)
}

/// The default, smooth scheme: the 2.6 l0 kernel and the pair collision with the density
/// feedback's time constant, without which its 1 ms and 10 ms runs take different feedbacks
/// (3.67 % apart; docs/validation.md#the-smooth-scheme).
#[test]
fn one_and_ten_millisecond_steps_give_the_same_pressures() {
    steps_agree("default (smooth)", &[]);
}

/// The improved scheme, the one for impact peaks, whose feedback is a fixed share per sub-step.
#[test]
fn one_and_ten_millisecond_steps_give_the_same_pressures_in_the_improved_scheme() {
    steps_agree("improved", &[(VR_SCHEME, IMPROVED)]);
}

fn steps_agree(setting: &str, parameters: &[(u32, c_int)]) {
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);
    for with_derivatives in [false, true] {
        let (p1, f1, m1) = sway_at_step(&fmu, &cb, 0.001, with_derivatives, parameters);
        let (p10, f10, m10) = sway_at_step(&fmu, &cb, 0.01, with_derivatives, parameters);
        let hydro = 1000.0 * 9.81 * (0.3 - 0.05);
        let dp = p1
            .iter()
            .zip(&p10)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let amp = f1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // The force is compared over the first 0.6 s. Near resonance the response grows and the
        // particle model's sensitivity (runs that differ in rounding drift apart) takes over:
        // with exact kinematics (no input handling involved) the last four windows of 1 ms and
        // 10 ms runs differ by 9-28 % of the amplitude depending on the shifting coefficient,
        // whatever the preconditioner, while the first six agree within 3 %.
        let df = f1[..6]
            .iter()
            .zip(&f10[..6])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!(
            "{setting}, derivatives {with_derivatives}: window-mean pressure differs by {:.2} % of hydrostatic, force by {:.1} % of its amplitude {amp:.2} N, mean 10 ms peak {m1:.0} vs {m10:.0} Pa",
            100.0 * dp / hydro,
            100.0 * df / amp
        );
        assert!(dp < 0.03 * hydro, "window-mean pressure differs by {dp} Pa");
        assert!(df < 0.15 * amp, "window-mean force differs by {df} N");
        assert!(
            (m1 - m10).abs() < 0.10 * m1,
            "mean 10 ms peak {m1} vs {m10}"
        );
    }
}

/// The default scheme is the smooth one; a sound speed in it runs but logs that impact peaks
/// take the impact scheme.
#[test]
fn a_sound_speed_in_the_smooth_scheme_warns_at_initialisation() {
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);
    let needle = "makes impact peaks spiky";
    for (scheme, warns) in [(SMOOTH, true), (IMPROVED, false), (IMPACT, false)] {
        sink.lock().unwrap().clear();
        let c = instantiate(&fmu, &cb, GUID);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(
                fmu.sym::<Setup>("fmi2SetupExperiment")(c, 0, 0.0, 0.0, 0, 0.0),
                OK
            );
            // Values are readable from initialisation mode on, where parameters are still set.
            assert_eq!(fmu.sym::<Simple>("fmi2EnterInitializationMode")(c), OK);
            let mut default_scheme: c_int = -1;
            assert_eq!(
                fmu.sym::<GetInteger>("fmi2GetInteger")(c, &VR_SCHEME, 1, &mut default_scheme),
                OK
            );
            assert_eq!(default_scheme, SMOOTH);
            assert_eq!(
                fmu.sym::<SetInteger>("fmi2SetInteger")(c, &VR_SCHEME, 1, &scheme),
                OK
            );
            assert_eq!(
                fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_SOUND_SPEED, 1, &10.0),
                OK
            );
            assert_eq!(fmu.sym::<Simple>("fmi2ExitInitializationMode")(c), OK);
            assert_eq!(fmu.sym::<DoStep>("fmi2DoStep")(c, 0.0, 0.01, 1), OK);
            fmu.sym::<Free>("fmi2FreeInstance")(c);
        }
        assert_eq!(
            logged(&sink, needle),
            warns,
            "scheme {scheme}: {:?}",
            sink.lock().unwrap()
        );
    }
}

#[test]
fn an_unstable_step_is_an_error_with_readable_outputs() {
    type GetBool = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut c_int) -> c_int;
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);
    let c = initialised(&fmu, &cb);
    run(&fmu, c, 0.0, 5);
    let vrs = [300u32, 330, 331];
    let mut before = [0.0; 3];
    let mut after = [0.0; 3];
    let mut healthy: c_int = 1;
    unsafe {
        assert_eq!(
            fmu.sym::<GetReal>("fmi2GetReal")(c, vrs.as_ptr(), 3, before.as_mut_ptr()),
            OK
        );
        // The master asks the tank to move 10 000 km within one 20 ms step (a unit error, say):
        // accelerations of 1e10 g that no sub-step can follow. (A 5 m or 20 m jump in 20 ms
        // runs, in 1300 or 2300 sub-steps, the wall guard keeping the fluid in; 50 m is refused.)
        assert_eq!(
            fmu.sym::<SetReal>("fmi2SetReal")(c, &VR_MOTION_X, 1, &1e7),
            OK
        );
        assert_eq!(fmu.sym::<DoStep>("fmi2DoStep")(c, 0.1, 0.02, 1), ERROR);
        assert!(
            logged(&sink, "fmi2DoStep from t = 0.1"),
            "{:?}",
            sink.lock().unwrap()
        );
        // The outputs of the last good step stay readable; the health flag says what happened.
        assert_eq!(
            fmu.sym::<GetReal>("fmi2GetReal")(c, vrs.as_ptr(), 3, after.as_mut_ptr()),
            OK
        );
        assert_eq!(before.map(f64::to_bits), after.map(f64::to_bits));
        assert_eq!(
            fmu.sym::<GetBool>("fmi2GetBoolean")(c, &410, 1, &mut healthy),
            OK
        );
        assert_eq!(healthy, 0);
        // No further step in the error state.
        assert_eq!(fmu.sym::<DoStep>("fmi2DoStep")(c, 0.1, 0.02, 1), ERROR);
        fmu.sym::<Free>("fmi2FreeInstance")(c);
    }
    println!("{}", sink.lock().unwrap().join("\n"));
}

#[test]
fn status_queries_answer_their_kind_and_refuse_others() {
    type RealStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut f64) -> c_int;
    type IntStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut c_int) -> c_int;
    let fmu = Fmu::load();
    let sink = Mutex::new(Vec::new());
    let cb = callbacks(&sink);
    let c = initialised(&fmu, &cb);
    run(&fmu, c, 0.0, 2);
    let (mut t, mut s, mut b) = (0.0, -1, -1);
    unsafe {
        // Kinds: 0 doStepStatus, 2 lastSuccessfulTime, 3 terminated.
        assert_eq!(fmu.sym::<RealStatus>("fmi2GetRealStatus")(c, 2, &mut t), OK);
        assert!((t - 0.04).abs() < 1e-12);
        assert_eq!(fmu.sym::<IntStatus>("fmi2GetStatus")(c, 0, &mut s), OK);
        assert_eq!(s, OK);
        assert_eq!(
            fmu.sym::<IntStatus>("fmi2GetBooleanStatus")(c, 3, &mut b),
            OK
        );
        assert_eq!(b, 0);
        assert_eq!(
            fmu.sym::<RealStatus>("fmi2GetRealStatus")(c, 0, &mut t),
            ERROR
        );
        assert!(logged(&sink, "is not a Real status"));
        assert_eq!(
            fmu.sym::<IntStatus>("fmi2GetStatus")(c, 0, std::ptr::null_mut()),
            ERROR
        );
        assert!(logged(&sink, "fmi2GetStatus: NULL value"));
        fmu.sym::<Free>("fmi2FreeInstance")(c);
    }
}
