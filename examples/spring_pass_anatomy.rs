//! Where the time of the AVX spring pass goes, beside its floor (the exact packed square root
//! and division with no memory traffic, `restitution bench`'s "floor"): on the bench's
//! 1459-point model-A disk, the pass (`Springs::add_forces_with(Kernel::Avx)`) is timed against
//! its parts, each rebuilt here from the public accessors with the kernel's operations:
//!
//! * `compute`: the gathers of the positions, the square root, the division and the forces g,
//!   stored to a buffer (no scatter);
//! * `scatter (run register)`: the kernel's scatter from that buffer (the first end's force
//!   kept in a register over its run of springs, a branch where the run changes);
//! * `scatter (plain)`: the same scatter as plain load–add–store on both ends (no branch);
//! * `fused, plain scatter`: compute and plain scatter in one loop, checked bit for bit against
//!   the kernel;
//! * `fused, run register, ends in one word`: the kernel's loop with both ends' offsets read as
//!   one 64-bit word per spring (one index load instead of two), checked bit for bit;
//! * `fused, run register, two groups per iteration`: both groups' forces computed, then both
//!   scattered, checked bit for bit;
//! * `fused, run register, k groups ahead`: the kernel's loop software-pipelined, the forces of
//!   group b + k computed before group b is scattered (the same scatter order), checked bit for
//!   bit at k = 2;
//! * `bench's timing`: the pass as `restitution bench` times it (f zeroed before each pass).
//!
//! The parts run in interleaved rounds (median of 9), so the host's noise falls on all alike;
//! a last table times the kernel against the offset of the force array from the positions
//! modulo 4 KiB.
//!
//! `cargo run --release --example spring_pass_anatomy -- [PASSES]` (default 20 000). Only on
//! x86-64 with AVX. Measurement only: nothing here is used by the simulator.
//!
//! Measured 2026-12-25 (AMD EPYC, 2 vCPUs, `-- 10000`, seven processes, every index read
//! unchecked): the floor was 0.93–1.01 ns a spring in every process. In the quiet ones: the
//! kernel 1.62–1.75 × the floor, compute alone 1.11–1.37 ×, the kernel's scatter alone
//! 0.79–0.85 ×, the plain scatter alone 1.06–1.13 ×, fused with the plain scatter within 5 % of
//! the kernel, ends in one word within 7 %, two groups per iteration or one to three groups
//! ahead 1–15 % slower. In the noisy ones every memory-bound part rose to 2.2–2.7 × while the
//! floor, which touches no memory, did not move. The offset of f from q changed nothing
//! beyond 5 %.

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;
use std::time::Instant;

use restitution::forces::springs::Kernel;
use restitution::integrate::Method;

struct Net {
    /// 2 i and 2 j per spring (interleaved offsets).
    i2: Vec<usize>,
    j2: Vec<usize>,
    /// 2 i in the low and 2 j in the high half of one word per spring.
    ij: Vec<u64>,
    ka: Vec<f64>,
    rest: Vec<f64>,
}

/// The kernel's scatter of one spring's force `gv` (ends `i`, `j`): the first end's force
/// kept in `acc` over its run of springs (stored, and the next run's loaded, where `i` changes),
/// the second end's updated in memory.
macro_rules! scatter {
    ($fp:expr, $cur:ident, $acc:ident, $i:expr, $j:expr, $gv:expr) => {{
        let (i, j, gv) = ($i, $j, $gv);
        if i != $cur {
            _mm_storeu_pd($fp.add($cur), $acc);
            $cur = i;
            $acc = _mm_loadu_pd($fp.add(i));
        }
        $acc = _mm_add_pd($acc, gv);
        _mm_storeu_pd($fp.add(j), _mm_sub_pd(_mm_loadu_pd($fp.add(j)), gv));
    }};
}

/// The forces g of springs b … b + 3 (the kernel's operations), as `[__m128d; 4]`; a macro so
/// that it is inlined into each `#[target_feature]` caller (a call would pass the registers
/// through memory).
macro_rules! group {
    ($n:expr, $qp:expr, $b:expr) => {{
        let (n, qp, b): (&Net, *const f64, usize) = ($n, $qp, $b);
        group!(diff |k: usize| _mm_sub_pd(_mm_loadu_pd(qp.add(*n.j2.get_unchecked(b + k))), _mm_loadu_pd(qp.add(*n.i2.get_unchecked(b + k)))); n, b)
    }};
    // With the position differences of springs b + k given by `$d`.
    (diff $d:expr; $n:expr, $b:expr) => {{
        let (n, b): (&Net, usize) = ($n, $b);
        let d = $d;
        let d02 = _mm256_set_m128d(d(2), d(0));
        let d13 = _mm256_set_m128d(d(3), d(1));
        let (s02, s13) = (_mm256_mul_pd(d02, d02), _mm256_mul_pd(d13, d13));
        let r2 = _mm256_add_pd(_mm256_unpacklo_pd(s02, s13), _mm256_unpackhi_pd(s02, s13));
        let r = _mm256_sqrt_pd(r2);
        let ka = _mm256_loadu_pd(n.ka.as_ptr().add(b));
        let l0 = _mm256_loadu_pd(n.rest.as_ptr().add(b));
        let s = _mm256_mul_pd(ka, _mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_div_pd(l0, r)));
        let g02 = _mm256_mul_pd(_mm256_unpacklo_pd(s, s), d02);
        let g13 = _mm256_mul_pd(_mm256_unpackhi_pd(s, s), d13);
        [
            _mm256_castpd256_pd128(g02),
            _mm256_castpd256_pd128(g13),
            _mm256_extractf128_pd::<1>(g02),
            _mm256_extractf128_pd::<1>(g13),
        ]
    }};
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn compute(n: &Net, q: &[f64], g: &mut [f64]) {
    let qp = q.as_ptr();
    for b in (0..n.i2.len() / 4 * 4).step_by(4) {
        // Stored as g0 g1 g2 g3, two values each.
        unsafe {
            let gs = group!(n, qp, b);
            for (k, gv) in gs.into_iter().enumerate() {
                _mm_storeu_pd(g.as_mut_ptr().add(2 * (b + k)), gv);
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn scatter_run(n: &Net, g: &[f64], f: &mut [f64]) {
    let m4 = n.i2.len() / 4 * 4;
    let fp = f.as_mut_ptr();
    let mut cur = 0usize;
    unsafe {
        let mut acc = _mm_loadu_pd(fp);
        for b in 0..m4 {
            let (i, j) = (*n.i2.get_unchecked(b), *n.j2.get_unchecked(b));
            let gv = _mm_loadu_pd(g.as_ptr().add(2 * b));
            scatter!(fp, cur, acc, i, j, gv);
        }
        _mm_storeu_pd(fp.add(cur), acc);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn scatter_plain(n: &Net, g: &[f64], f: &mut [f64]) {
    let m4 = n.i2.len() / 4 * 4;
    let fp = f.as_mut_ptr();
    unsafe {
        for b in 0..m4 {
            let (i, j) = (*n.i2.get_unchecked(b), *n.j2.get_unchecked(b));
            let gv = _mm_loadu_pd(g.as_ptr().add(2 * b));
            _mm_storeu_pd(fp.add(i), _mm_add_pd(_mm_loadu_pd(fp.add(i)), gv));
            _mm_storeu_pd(fp.add(j), _mm_sub_pd(_mm_loadu_pd(fp.add(j)), gv));
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn fused_plain(n: &Net, q: &[f64], f: &mut [f64]) {
    let (qp, fp) = (q.as_ptr(), f.as_mut_ptr());
    for b in (0..n.i2.len() / 4 * 4).step_by(4) {
        unsafe {
            let gs = group!(n, qp, b);
            for (k, gv) in gs.into_iter().enumerate() {
                let (i, j) = (*n.i2.get_unchecked(b + k), *n.j2.get_unchecked(b + k));
                _mm_storeu_pd(fp.add(i), _mm_add_pd(_mm_loadu_pd(fp.add(i)), gv));
                _mm_storeu_pd(fp.add(j), _mm_sub_pd(_mm_loadu_pd(fp.add(j)), gv));
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn fused_run_packed(n: &Net, q: &[f64], f: &mut [f64]) {
    let m4 = n.ij.len() / 4 * 4;
    let (qp, fp) = (q.as_ptr(), f.as_mut_ptr());
    let mut cur = 0usize;
    let mut b = 0;
    unsafe {
        let mut acc = _mm_loadu_pd(fp);
        while b < m4 {
            let w: [u64; 4] = std::array::from_fn(|k| *n.ij.get_unchecked(b + k));
            let ix = |k: usize| (w[k] & 0xffff_ffff) as usize;
            let jx = |k: usize| (w[k] >> 32) as usize;
            let gs = group!(diff |k: usize| _mm_sub_pd(_mm_loadu_pd(qp.add(jx(k))), _mm_loadu_pd(qp.add(ix(k)))); n, b);
            for (k, gv) in gs.into_iter().enumerate() {
                let (i, j) = (ix(k), jx(k));
                scatter!(fp, cur, acc, i, j, gv);
            }
            b += 4;
        }
        _mm_storeu_pd(fp.add(cur), acc);
    }
}

/// The kernel's loop software-pipelined by `AHEAD` groups (at most 3): the forces of group
/// b + AHEAD are computed before group b is scattered (the scatter's order, hence the bits,
/// unchanged).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn fused_run_ahead<const AHEAD: usize>(n: &Net, q: &[f64], f: &mut [f64]) {
    let groups = n.i2.len() / 4;
    let (qp, fp) = (q.as_ptr(), f.as_mut_ptr());
    let mut cur = 0usize;
    unsafe {
        let mut acc = _mm_loadu_pd(fp);
        let mut ring: [[__m128d; 4]; 4] = [[_mm_setzero_pd(); 4]; 4];
        for k in 0..AHEAD.min(groups) {
            ring[k % 4] = group!(n, qp, 4 * k);
        }
        for gi in 0..groups {
            let gs = ring[gi % 4];
            if gi + AHEAD < groups {
                ring[(gi + AHEAD) % 4] = group!(n, qp, 4 * (gi + AHEAD));
            }
            for (k, gv) in gs.into_iter().enumerate() {
                let (i, j) = (*n.i2.get_unchecked(4 * gi + k), *n.j2.get_unchecked(4 * gi + k));
                scatter!(fp, cur, acc, i, j, gv);
            }
        }
        _mm_storeu_pd(fp.add(cur), acc);
    }
}

/// The kernel's loop unrolled by two groups: both groups' forces computed, then both
/// scattered in order (the same scatter order, hence the same bits).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn fused_run_pairs(n: &Net, q: &[f64], f: &mut [f64]) {
    let groups = n.i2.len() / 4;
    let (qp, fp) = (q.as_ptr(), f.as_mut_ptr());
    let mut cur = 0usize;
    unsafe {
        let mut acc = _mm_loadu_pd(fp);
        let mut gi = 0;
        while gi < groups {
            let two = gi + 1 < groups;
            let ga = group!(n, qp, 4 * gi);
            let gb = if two { group!(n, qp, 4 * gi + 4) } else { ga };
            let count = if two { 8 } else { 4 };
            for k in 0..count {
                let gv = if k < 4 { ga[k] } else { gb[k - 4] };
                let (i, j) = (*n.i2.get_unchecked(4 * gi + k), *n.j2.get_unchecked(4 * gi + k));
                scatter!(fp, cur, acc, i, j, gv);
            }
            gi += 2;
        }
        _mm_storeu_pd(fp.add(cur), acc);
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[cfg(target_arch = "x86_64")]
fn main() {
    if !restitution::forces::springs::avx_available() {
        eprintln!("spring_pass_anatomy: this CPU has no AVX");
        std::process::exit(2);
    }
    let passes: u64 = match std::env::args().nth(1).map(|a| a.parse()) {
        None => 20_000,
        Some(Ok(p)) if p > 0 => p,
        Some(_) => {
            eprintln!("usage: spring_pass_anatomy [PASSES > 0]");
            std::process::exit(2);
        }
    };
    let sim = restitution::bench::model_a_scene(Method::VelocityVerlet).expect("the bench's scene builds");
    let sp = &sim.model.springs;
    let m = sp.len() / 4 * 4;
    let net = Net {
        i2: (0..m).map(|b| 2 * sp.ends(b).0).collect(),
        j2: (0..m).map(|b| 2 * sp.ends(b).1).collect(),
        ka: (0..m).map(|b| sp.law(b).ka).collect(),
        rest: (0..m).map(|b| sp.rest(b)).collect(),
        ij: (0..m).map(|b| (2 * sp.ends(b).0 as u64) | ((2 * sp.ends(b).1 as u64) << 32)).collect(),
    };
    assert!(sp.law(0).kb == 0.0, "the anatomy rebuilds the linear pass only");
    let q = &sim.state.q;
    let n2 = q.len();
    // Bit identity of the fused plain variant against the kernel (over its first m springs,
    // which the kernel packs in the same groups of four).
    let mut reference = restitution::forces::springs::Springs::new(n2 / 2, Default::default());
    for b in 0..m {
        let (i, j) = sp.ends(b);
        reference.push(i as u32, j as u32, sp.rest(b), sp.law(b));
    }
    let (mut fa, mut fb) = (vec![0.0; n2], vec![0.0; n2]);
    reference.add_forces_with(Kernel::Avx, q, &mut fa);
    // SAFETY: AVX checked above; indices come from the checked spring set.
    unsafe { fused_plain(&net, q, &mut fb) };
    let same = fa.iter().zip(&fb).all(|(a, b)| a.to_bits() == b.to_bits());
    let mut fc = vec![0.0; n2];
    // SAFETY: as above.
    unsafe { fused_run_packed(&net, q, &mut fc) };
    let same_packed = fa.iter().zip(&fc).all(|(a, b)| a.to_bits() == b.to_bits());
    let mut fd = vec![0.0; n2];
    // SAFETY: as above.
    unsafe { fused_run_ahead::<2>(&net, q, &mut fd) };
    let same_ahead = fa.iter().zip(&fd).all(|(a, b)| a.to_bits() == b.to_bits());
    let mut fe = vec![0.0; n2];
    // SAFETY: as above.
    unsafe { fused_run_pairs(&net, q, &mut fe) };
    let same_pairs = fa.iter().zip(&fe).all(|(a, b)| a.to_bits() == b.to_bits());
    let mut g = vec![0.0; 2 * m];
    let mut f = vec![0.0; n2];
    let mut bench_springs = sim.model.springs.clone();
    bench_springs.set_kernel(Kernel::Avx);
    // SAFETY (the unsafe calls below): AVX checked above; indices from the checked spring set;
    // buffers sized.
    let mut parts: Vec<(&str, Box<dyn FnMut(&mut [f64], &mut [f64]) + '_>)> = vec![
        (
            "kernel (Springs::add_forces_with, Avx)",
            Box::new(|f: &mut [f64], _: &mut [f64]| reference.add_forces_with(Kernel::Avx, q, f)),
        ),
        (
            "compute (gathers, sqrt, div, g; no scatter)",
            Box::new(|_: &mut [f64], g: &mut [f64]| unsafe { compute(&net, q, g) }),
        ),
        ("scatter (run register, branch)", Box::new(|f: &mut [f64], g: &mut [f64]| unsafe { scatter_run(&net, g, f) })),
        (
            "scatter (plain load-add-store)",
            Box::new(|f: &mut [f64], g: &mut [f64]| unsafe { scatter_plain(&net, g, f) }),
        ),
        ("fused, plain scatter", Box::new(|f: &mut [f64], _: &mut [f64]| unsafe { fused_plain(&net, q, f) })),
        (
            "fused, run register, ends in one word",
            Box::new(|f: &mut [f64], _: &mut [f64]| unsafe { fused_run_packed(&net, q, f) }),
        ),
        (
            "fused, run register, two groups per iteration",
            Box::new(|f: &mut [f64], _: &mut [f64]| unsafe { fused_run_pairs(&net, q, f) }),
        ),
        (
            "fused, run register, 1 group ahead",
            Box::new(|f: &mut [f64], _: &mut [f64]| unsafe { fused_run_ahead::<1>(&net, q, f) }),
        ),
        (
            "fused, run register, 2 groups ahead",
            Box::new(|f: &mut [f64], _: &mut [f64]| unsafe { fused_run_ahead::<2>(&net, q, f) }),
        ),
        (
            "fused, run register, 3 groups ahead",
            Box::new(|f: &mut [f64], _: &mut [f64]| unsafe { fused_run_ahead::<3>(&net, q, f) }),
        ),
        (
            "bench's timing (f zeroed, then the pass)",
            Box::new(|f: &mut [f64], _: &mut [f64]| {
                f.fill(0.0);
                bench_springs.add_forces(q, &[], f)
            }),
        ),
    ];
    // Rounds: every part once per round, so the machine's noise falls on all alike.
    const ROUNDS: usize = 9;
    let mut times: Vec<Vec<f64>> = vec![vec![]; parts.len() + 1];
    for _ in 0..ROUNDS {
        times[0].push(restitution::bench::floor_ns_per_spring(Kernel::Avx, m, passes, 1));
        for (k, (_, run)) in parts.iter_mut().enumerate() {
            let start = Instant::now();
            for _ in 0..passes {
                run(&mut f, &mut g);
            }
            times[k + 1].push(start.elapsed().as_secs_f64() * 1e9 / (passes as f64 * m as f64));
        }
    }
    std::hint::black_box((&f, &g));
    let floor = median(times[0].clone());
    let rows: Vec<(String, f64)> =
        parts.iter().enumerate().map(|(k, (label, _))| (label.to_string(), median(times[k + 1].clone()))).collect();
    println!("{} springs of the bench's 1459-point disk, {passes} passes, median of {ROUNDS} interleaved rounds", m);
    println!("{:<46} {:>9} {:>8}", "part", "ns/spring", "/floor");
    println!("{:<46} {:>9.3} {:>8.3}", "floor (packed sqrt + div, no memory)", floor, 1.0);
    for (label, ns) in rows {
        println!("{:<46} {:>9.3} {:>8.3}", label, ns, ns / floor);
    }
    println!("bit-identical to the kernel: fused plain scatter {same}, ends in one word {same_packed}, 2 groups ahead {same_ahead}, two groups per iteration {same_pairs}");
    // The kernel against the offset of the force array from the positions, modulo 4 KiB (a
    // load of q whose address matches an earlier store to f in its low 12 bits waits on it:
    // 4K aliasing). Both arrays are placed in one page-aligned buffer each.
    println!("kernel against (f − q) mod 4096 bytes:");
    let page = 4096 / 8;
    let mut qb = vec![0.0f64; n2 + 2 * page];
    let q0 = (page - (qb.as_ptr() as usize / 8) % page) % page;
    qb[q0..q0 + n2].copy_from_slice(q);
    let mut fb = vec![0.0f64; n2 + 2 * page];
    let f0 = (page - (fb.as_ptr() as usize / 8) % page) % page;
    let offsets = [0usize, 8, 64, 256, 1024, 2048, 3072];
    let mut t: Vec<Vec<f64>> = vec![vec![]; offsets.len()];
    for _ in 0..ROUNDS {
        for (k, &off) in offsets.iter().enumerate() {
            let (qs, fs) = (&qb[q0..q0 + n2], &mut fb[f0 + off / 8..f0 + off / 8 + n2]);
            let start = Instant::now();
            for _ in 0..passes {
                reference.add_forces_with(Kernel::Avx, qs, fs);
            }
            t[k].push(start.elapsed().as_secs_f64() * 1e9 / (passes as f64 * m as f64));
        }
    }
    for (k, &off) in offsets.iter().enumerate() {
        let ns = median(t[k].clone());
        println!("  {off:>5} B  {ns:.3} ns/spring  {:.3} × floor", ns / floor);
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn main() {
    eprintln!("spring_pass_anatomy: x86-64 only");
    std::process::exit(2);
}
