//! A team of threads that run one PPE solve together, each on its share of the rows, in step
//! at spin barriers (SPMD, as in MPI codes, on shared memory).
//!
//! Why not rayon's fork-join: a PCG iteration with a multigrid V-cycle is some thirty dependent
//! passes over vectors of a few thousand entries, each a few microseconds. A fork-join there
//! costs about as much as the pass (the idle worker is asleep by then and has to be woken).
//! Team members are woken once per solve and then meet at barriers that cost far less.
//!
//! Shared vectors are arrays of atomics accessed with relaxed ordering (plain loads and stores
//! on x86-64 and AArch64); the barrier's acquire/release orders them. So the code is safe Rust,
//! and a member that reads a row another one writes between two barriers is a bug the barrier
//! placement rules out, not undefined behaviour.
//!
//! Determinism: the rows of a member depend only on the row count and the team size, and every
//! reduction adds the members' partial sums in member order.

use std::cell::Cell;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, AtomicUsize, Ordering};

/// Spins (about 10 us) before a waiting member starts yielding its core, so that a team that
/// shares its cores with other work (more threads than cores, instances side by side) does not
/// starve the member it waits for (docs/performance.md#several-instances).
const SPINS_BEFORE_YIELD: u32 = 200;

/// A reusable barrier for the team's members; poisoned when a member panics, so the others
/// panic too instead of waiting for ever.
struct SpinBarrier {
    size: usize,
    arrived: AtomicUsize,
    generation: AtomicUsize,
    poisoned: AtomicBool,
}

impl SpinBarrier {
    fn new(size: usize) -> Self {
        Self {
            size,
            arrived: AtomicUsize::new(0),
            generation: AtomicUsize::new(0),
            poisoned: AtomicBool::new(false),
        }
    }

    fn wait(&self) {
        let generation = self.generation.load(Ordering::Acquire);
        if self.arrived.fetch_add(1, Ordering::AcqRel) + 1 == self.size {
            // Reset before releasing: a released member may arrive at the next barrier at once.
            self.arrived.store(0, Ordering::Relaxed);
            self.generation.fetch_add(1, Ordering::Release);
            return;
        }
        let mut spins = 0u32;
        while self.generation.load(Ordering::Acquire) == generation {
            assert!(
                !self.poisoned.load(Ordering::Relaxed),
                "a member of the PPE team panicked"
            );
            if spins < SPINS_BEFORE_YIELD {
                spins += 1;
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
    }
}

/// Poisons the barrier if its member unwinds.
struct PoisonOnPanic<'a>(&'a SpinBarrier);

impl Drop for PoisonOnPanic<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.poisoned.store(true, Ordering::Relaxed);
        }
    }
}

/// What the members share: the barrier and two sets of reduction slots (alternating, so a
/// reduction can reuse its slots after one barrier instead of two).
struct Shared {
    barrier: SpinBarrier,
    slots: [Vec<AtomicU64>; 2],
}

/// One member's view of the team.
pub struct Member<'a> {
    index: usize,
    size: usize,
    shared: Option<&'a Shared>,
    parity: Cell<usize>,
}

impl Member<'static> {
    /// A team of one: the serial algorithm, barriers are no-ops.
    pub fn solo() -> Self {
        Member {
            index: 0,
            size: 1,
            shared: None,
            parity: Cell::new(0),
        }
    }
}

impl Member<'_> {
    pub fn index(&self) -> usize {
        self.index
    }

    /// Whether the team has more than this member.
    pub fn is_shared(&self) -> bool {
        self.size > 1
    }

    /// Whether this member does the team's serial parts (the coarsest solve).
    pub fn is_leader(&self) -> bool {
        self.index == 0
    }

    /// This member's share of 0..n: contiguous, in member order.
    pub fn rows(&self, n: usize) -> Range<usize> {
        n * self.index / self.size..n * (self.index + 1) / self.size
    }

    /// This member's share of the rows of a CSR matrix with row pointers `ptr` (rows + 1
    /// entries), balanced by stored entries rather than rows (wall rows have half the
    /// neighbours of interior ones, and the walls come last).
    pub fn rows_by_entries<P: Copy>(&self, ptr: &[P]) -> Range<usize>
    where
        u64: TryFrom<P>,
    {
        let n = ptr.len() - 1;
        let at = |p: P| u64::try_from(p).unwrap_or(u64::MAX);
        let (total, size) = (at(ptr[n]), self.size as u64);
        let boundary = |k: usize| match k {
            0 => 0,
            k if k == self.size => n,
            k => ptr[..n].partition_point(|&p| at(p) * size < total * k as u64),
        };
        boundary(self.index)..boundary(self.index + 1)
    }

    /// Waits until every member got here; what they wrote before is visible after.
    pub fn sync(&self) {
        if let Some(s) = self.shared {
            s.barrier.wait();
        }
    }

    /// The sum of every member's `part`, added in member order (the same on every member).
    pub fn sum(&self, part: f64) -> f64 {
        let Some(s) = self.shared else {
            return part;
        };
        let slots = &s.slots[self.parity.get()];
        self.parity.set(1 - self.parity.get());
        slots[self.index].store(part.to_bits(), Ordering::Relaxed);
        s.barrier.wait();
        slots
            .iter()
            .map(|v| f64::from_bits(v.load(Ordering::Relaxed)))
            .fold(0.0, |a, b| a + b)
    }
}

/// Runs `work` on a team of `size` members: the first `size` workers of the current rayon
/// pool, by a broadcast: the pool's threads live on, so the OS keeps them on their cores (a
/// helper thread spawned per solve lands next to the caller and gains almost nothing over one
/// thread). Returns member 0's result. `size` is capped at the pool's thread count; workers beyond it return at once.
///
/// A member waits at barriers without running other rayon jobs, so two teams in one pool at
/// once could each hold a worker the other needs. A team therefore only forms when called from
/// a worker of a pool that nothing else uses meanwhile (the solver's own pool, whose advances
/// take turns); from any other thread, e.g. a test harness on the global pool, it is a team
/// of one.
pub fn run<R: Send>(size: usize, work: impl Fn(&Member) -> R + Sync) -> R {
    let size = size.min(rayon::current_num_threads());
    if size <= 1 || rayon::current_thread_index().is_none() {
        return work(&Member::solo());
    }
    let shared = Shared {
        barrier: SpinBarrier::new(size),
        slots: [
            (0..size).map(|_| AtomicU64::new(0)).collect(),
            (0..size).map(|_| AtomicU64::new(0)).collect(),
        ],
    };
    let results = rayon::broadcast(|ctx| {
        if ctx.index() >= size {
            return None;
        }
        let m = Member {
            index: ctx.index(),
            size,
            shared: Some(&shared),
            parity: Cell::new(0),
        };
        let _poison = PoisonOnPanic(&shared.barrier);
        Some(work(&m))
    });
    results
        .into_iter()
        .next()
        .flatten()
        .expect("member 0 of a team returns its result")
}

/// A vector the members read and write in place (f32 or f64 stored as bits).
pub struct SharedVec<T: Bits> {
    bits: Vec<T::Atomic>,
}

/// A float type and the atomic that holds its bits.
pub trait Bits: Copy {
    type Atomic: Sync + Send;
    fn atomic(self) -> Self::Atomic;
    fn load(a: &Self::Atomic) -> Self;
    fn store(a: &Self::Atomic, v: Self);
}

impl Bits for f32 {
    type Atomic = AtomicU32;
    fn atomic(self) -> AtomicU32 {
        AtomicU32::new(self.to_bits())
    }
    #[inline(always)]
    fn load(a: &AtomicU32) -> f32 {
        f32::from_bits(a.load(Ordering::Relaxed))
    }
    #[inline(always)]
    fn store(a: &AtomicU32, v: f32) {
        a.store(v.to_bits(), Ordering::Relaxed)
    }
}

impl Bits for f64 {
    type Atomic = AtomicU64;
    fn atomic(self) -> AtomicU64 {
        AtomicU64::new(self.to_bits())
    }
    #[inline(always)]
    fn load(a: &AtomicU64) -> f64 {
        f64::from_bits(a.load(Ordering::Relaxed))
    }
    #[inline(always)]
    fn store(a: &AtomicU64, v: f64) {
        a.store(v.to_bits(), Ordering::Relaxed)
    }
}

impl<T: Bits + Default> SharedVec<T> {
    pub fn zeros(n: usize) -> Self {
        Self {
            bits: (0..n).map(|_| T::default().atomic()).collect(),
        }
    }
}

impl<T: Bits> SharedVec<T> {
    pub fn from_slice(v: &[T]) -> Self {
        Self {
            bits: v.iter().map(|&x| x.atomic()).collect(),
        }
    }

    pub fn len(&self) -> usize {
        self.bits.len()
    }

    pub fn is_empty(&self) -> bool {
        self.bits.is_empty()
    }

    #[inline(always)]
    pub fn get(&self, i: usize) -> T {
        T::load(&self.bits[i])
    }

    #[inline(always)]
    pub fn set(&self, i: usize, v: T) {
        T::store(&self.bits[i], v)
    }

    pub fn copy_to(&self, out: &mut [T]) {
        out.iter_mut()
            .zip(&self.bits)
            .for_each(|(o, a)| *o = T::load(a));
    }
}

/// Read access by index, for kernels that take a plain slice or a shared vector.
pub trait Gather<T> {
    fn at(&self, i: usize) -> T;
}

impl<T: Copy> Gather<T> for [T] {
    #[inline(always)]
    fn at(&self, i: usize) -> T {
        self[i]
    }
}

impl<T: Bits> Gather<T> for SharedVec<T> {
    #[inline(always)]
    fn at(&self, i: usize) -> T {
        self.get(i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pool of its own for each test: teams must not share one (see `run`).
    fn in_pool<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("test pool")
            .install(f)
    }

    #[test]
    fn members_split_rows_and_sum_in_order() {
        for size in 1..=3 {
            let v = SharedVec::<f64>::zeros(10);
            let total = in_pool(3, || {
                run(size, |m| {
                    for i in m.rows(10) {
                        v.set(i, i as f64 + 1.0);
                    }
                    m.sync();
                    // Every member sees every row after the barrier.
                    let seen: f64 = (0..10).map(|i| v.get(i)).sum();
                    let mine: f64 = m.rows(10).map(|i| v.get(i)).sum();
                    let sum = m.sum(mine);
                    assert_eq!(seen, 55.0);
                    assert_eq!(m.sum(1.0), size as f64);
                    sum
                })
            });
            assert_eq!(total, 55.0);
        }
    }

    #[test]
    fn entry_balanced_rows_cover_the_matrix_in_order() {
        // Rows 0-3 hold 1 entry each, rows 4-5 hold 10: two members split the 24 entries.
        let ptr: Vec<u32> = vec![0, 1, 2, 3, 4, 14, 24];
        let shares = in_pool(2, || {
            let got = std::sync::Mutex::new(Vec::new());
            run(2, |m| {
                got.lock()
                    .unwrap()
                    .push((m.index(), m.rows_by_entries(&ptr)));
            });
            let mut v = got.into_inner().unwrap();
            v.sort_by_key(|e| e.0);
            v
        });
        assert_eq!(shares, vec![(0, 0..5), (1, 5..6)]);
    }

    #[test]
    fn a_panicking_member_does_not_hang_the_team() {
        let r = std::panic::catch_unwind(|| {
            in_pool(2, || {
                run(2, |m| {
                    if m.index() == 1 {
                        panic!("member 1 fails");
                    }
                    m.sync();
                    m.sync();
                })
            })
        });
        assert!(r.is_err());
    }
}
