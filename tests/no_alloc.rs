//! The per-frequency work of the generated (fixed-size) path, of a file's planned sparse solve
//! and of the pole-residue form,
//! and each step of a fixed-size simulation, allocate nothing: counted by a global
//! allocator, per thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use railvib::model_runtime::{kmh, LinearSystem, Prepared, Response};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

fn sweep_frequencies<S: LinearSystem + ?Sized>(sys: &S) -> f64 {
    let mut response = Response::new(sys, kmh(200.0)).unwrap();
    let mut out = [0.0; 3];
    let mut acc = 0.0;
    let n = allocations_during(|| {
        for k in 0..20_000 {
            let w = 0.01 * k as f64;
            assert!(response.transfer_squared(w, &mut out));
            acc += out.iter().sum::<f64>();
        }
    });
    assert_eq!(n, 0, "the per-frequency loop allocated {n} times");
    acc
}

#[test]
fn generated_and_modal_hot_loops_do_not_allocate() {
    let fixed = railvib::Flexible::assemble(&Default::default());
    let a = sweep_frequencies(&fixed);
    // The generated sparse solver, as the registry's compiled models use it.
    let generated = railvib::Flexible::system(&Default::default());
    let g = sweep_frequencies(&generated);
    assert!((a / g - 1.0).abs() < 1e-9, "{a} vs {g}");
    let model = railvib::models::find("flexible").unwrap();
    let prepared = Prepared::new(model, &[]).unwrap();
    let b = sweep_frequencies(prepared.modal().unwrap());
    assert!((a / b - 1.0).abs() < 1e-9, "{a} vs {b}");
    // The sparse solve a file loaded at run time gets (planned at load time): its workspace
    // is the thread's, allocated by the first solve (the warm-up below) and reused.
    let file =
        railvib::model_runtime::Interpreted::from_file(std::path::Path::new("models/flexible.rv"))
            .unwrap();
    let interpreted = railvib::model_runtime::Model::build(&file, &[]).unwrap();
    let mut warm = [num_complex::Complex64::new(0.0, 0.0); 12];
    assert!(interpreted.output_receptance(1.0, &mut warm));
    let c = sweep_frequencies(interpreted.as_ref());
    assert!((a / c - 1.0).abs() < 1e-9, "{a} vs {c}");
    // The counter works: the dynamic path allocates in each solve.
    let dynamic = fixed.to_dyn();
    let mut y = vec![num_complex::Complex64::new(0.0, 0.0); 12];
    let n = allocations_during(|| {
        dynamic.output_receptance(1.0, &mut y);
    });
    assert!(n > 0);
}

#[test]
fn a_fixed_size_simulation_allocates_nothing_per_step() {
    // Twice the track is 90 000 more steps at 1 ms; the allocations (profile, FFT plan,
    // output buffers) do not grow with them.
    use railvib::model_runtime::timedomain::{simulate, SimulationOptions};
    use railvib::model_runtime::OreB176;
    let sys = railvib::Flexible::assemble(&Default::default());
    let opts = SimulationOptions {
        transient_s: 0.0,
        ..Default::default()
    };
    let run = |length: f64| {
        allocations_during(|| {
            simulate(&sys, &OreB176::default(), kmh(200.0), length, &opts).unwrap();
        })
    };
    let (short, long) = (run(5_000.0), run(10_000.0));
    assert!(long.abs_diff(short) < 100, "{short} vs {long} allocations");
}
