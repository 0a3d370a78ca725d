//! The integration loop of the generated path allocates nothing: a counting global allocator
//! (per thread, so the test harness's other threads do not count) is read at the first sample
//! and again at `finish`, which bracket every step of the run.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use halfcar_core::batch::{Scenario, simulate_lanes};
use halfcar_core::road::{HalfSineBump, Road, RoadSpec, Step};
use halfcar_core::{
    LinearModel, Method, Observer, Paper8x8, Sample, SimOptions, halfcar, simulate,
};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

// SAFETY: forwards to `System`; the counter is a const-initialised thread-local `Cell`, which
// neither allocates nor has a destructor.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

halfcar! {
    /// The largest layout the macro accepts: 64 axles, 0.5 m apart.
    struct Sixty4 { axles: [
        15.75, 15.25, 14.75, 14.25, 13.75, 13.25, 12.75, 12.25, 11.75, 11.25, 10.75, 10.25,
        9.75, 9.25, 8.75, 8.25, 7.75, 7.25, 6.75, 6.25, 5.75, 5.25, 4.75, 4.25, 3.75, 3.25,
        2.75, 2.25, 1.75, 1.25, 0.75, 0.25, -0.25, -0.75, -1.25, -1.75, -2.25, -2.75, -3.25,
        -3.75, -4.25, -4.75, -5.25, -5.75, -6.25, -6.75, -7.25, -7.75, -8.25, -8.75, -9.25,
        -9.75, -10.25, -10.75, -11.25, -11.75, -12.25, -12.75, -13.25, -13.75, -14.25, -14.75,
        -15.25, -15.75,
    ] }
}

/// Counts allocations between the first sample and `finish`.
#[derive(Default)]
struct Bracket {
    first: Option<u64>,
    during: Option<u64>,
    samples: usize,
    peak: f64,
}

impl Observer for Bracket {
    fn observe(&mut self, s: &Sample<'_>) {
        if self.first.is_none() {
            self.first = Some(allocations());
        }
        self.samples += 1;
        self.peak = self.peak.max(s.bounce().abs());
    }
    fn finish(&mut self) {
        self.during = Some(allocations() - self.first.expect("at least one sample"));
    }
}

fn during<M: LinearModel, R: Road + ?Sized>(model: &M, road: &R, method: Method) -> (u64, usize) {
    let opts = SimOptions {
        speed: 10.0,
        t_end: 3.0,
        dt: 1e-4,
        method,
        ..SimOptions::default()
    };
    let mut b = Bracket::default();
    simulate(model, road, &opts, &mut b).unwrap();
    assert!(
        b.peak > 0.01,
        "the run met the road: peak bounce {} m",
        b.peak
    );
    (b.during.unwrap(), b.samples)
}

#[test]
fn rk4_on_a_generated_model_allocates_nothing_per_step() {
    let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let bump = HalfSineBump::builder()
        .height(0.1)
        .length(1.0)
        .at_distance(10.0)
        .unwrap();
    let boxed: Box<dyn Road> = RoadSpec::paper().build(10.0).unwrap();
    for (name, road) in [
        ("step", &step as &dyn Road),
        ("bump", &bump),
        ("boxed", boxed.as_ref()),
    ] {
        let (n, samples) = during(&Paper8x8::paper(), road, Method::Rk4);
        assert_eq!(samples, 30_001);
        assert_eq!(n, 0, "{name}: {n} allocations in the loop");
    }
}

#[test]
fn rk4_on_64_axles_allocates_nothing_per_step() {
    assert_eq!(Sixty4::STATES, 132);
    let step = Step::builder().height(0.1).at_distance(10.0).unwrap();
    assert_eq!(during(&Sixty4::paper(), &step, Method::Rk4), (0, 30_001));
}

#[test]
fn dopri5_on_a_generated_model_allocates_nothing_per_step() {
    let bump = HalfSineBump::builder()
        .height(0.1)
        .length(1.0)
        .at_distance(10.0)
        .unwrap();
    assert_eq!(
        during(&Paper8x8::paper(), &bump, Method::Dopri5),
        (0, 30_001)
    );
}

#[test]
fn batched_lanes_allocate_nothing_per_step() {
    let road = Step::builder().height(0.1).at_distance(10.0).unwrap();
    let cars = [
        Paper8x8::paper(),
        Paper8x8::paper(),
        Paper8x8::paper(),
        Paper8x8::paper(),
    ];
    let lanes = core::array::from_fn(|j| Scenario {
        model: &cars[j],
        road: &road,
        speed: 8.0 + j as f64,
    });
    let opts = SimOptions {
        t_end: 3.0,
        dt: 1e-4,
        ..SimOptions::default()
    };
    let mut out: [Bracket; 4] = Default::default();
    simulate_lanes(lanes, &opts, &mut out).unwrap();
    // Lane 0's bracket opens first and closes last but one: it spans the whole loop.
    assert_eq!(out[0].during, Some(0));
    assert!(out.iter().all(|b| b.samples == 30_001 && b.peak > 0.05));
}
