//! The fused steppers' light passes over the flat vectors. Each is one loop of IEEE
//! multiplications and additions (no fused multiply–add), compiled twice: for the x86-64
//! baseline (2 lanes) and, chosen at run time, with AVX (4 lanes). Elementwise arithmetic
//! is the same in both, so they give the same bits; AVX only retires fewer instructions.

/// Defines `pub fn $name(args)` dispatching to an AVX build of `$body` where the CPU has it.
macro_rules! multiversion {
    ($(#[$doc:meta])* fn $name:ident($($arg:ident: $ty:ty),*) $body:block) => {
        $(#[$doc])*
        #[inline]
        pub fn $name($($arg: $ty),*) {
            #[inline(always)]
            fn body($($arg: $ty),*) $body
            #[cfg(target_arch = "x86_64")]
            {
                /// # Safety
                /// The CPU must support AVX.
                #[target_feature(enable = "avx")]
                unsafe fn avx($($arg: $ty),*) {
                    body($($arg),*)
                }
                if crate::forces::springs::avx_available() {
                    // SAFETY: checked just above.
                    return unsafe { avx($($arg),*) };
                }
            }
            body($($arg),*)
        }
    };
}

multiversion! {
    /// v += kh a; q += dh v; a = 0 (velocity Verlet's half kick and drift, clearing the
    /// force buffer for the next evaluation).
    fn kick_drift_zero(q: &mut [f64], v: &mut [f64], a: &mut [f64], kh: f64, dh: f64) {
        let n = q.len().min(v.len()).min(a.len());
        let (q, v, a) = (&mut q[..n], &mut v[..n], &mut a[..n]);
        for k in 0..n {
            v[k] += kh * a[k];
            q[k] += dh * v[k];
            a[k] = 0.0;
        }
    }
}

multiversion! {
    /// a *= w; v += kh a (forces to accelerations, and velocity Verlet's closing half kick).
    fn scale_kick(v: &mut [f64], a: &mut [f64], w: &[f64], kh: f64) {
        let n = v.len().min(a.len()).min(w.len());
        let (v, a, w) = (&mut v[..n], &mut a[..n], &w[..n]);
        for k in 0..n {
            a[k] *= w[k];
            v[k] += kh * a[k];
        }
    }
}

multiversion! {
    /// v += kh (a w); q += dh v; a = 0 (a composition stage: scaling, kick, next drift and the
    /// clearing of the force buffer).
    fn scaled_kick_drift_zero(q: &mut [f64], v: &mut [f64], a: &mut [f64], w: &[f64], kh: f64, dh: f64) {
        let n = q.len().min(v.len()).min(a.len()).min(w.len());
        let (q, v, a, w) = (&mut q[..n], &mut v[..n], &mut a[..n], &w[..n]);
        for k in 0..n {
            v[k] += kh * (a[k] * w[k]);
            q[k] += dh * v[k];
            a[k] = 0.0;
        }
    }
}

multiversion! {
    /// RK4's first stage: k1 = (v0, a0 = f w) into (dq, dv); the next stage state
    /// y0 + ch k1 into (sq, sv); f = 0.
    fn rk4_first(q: &[f64], v: &[f64], f: &mut [f64], w: &[f64], dq: &mut [f64], dv: &mut [f64], sq: &mut [f64], sv: &mut [f64], ch: f64) {
        let n = q.len();
        let (v, f, w, dq, dv, sq, sv) = (&v[..n], &mut f[..n], &w[..n], &mut dq[..n], &mut dv[..n], &mut sq[..n], &mut sv[..n]);
        for i in 0..n {
            let acc = f[i] * w[i];
            dq[i] = v[i];
            dv[i] = acc;
            sq[i] = q[i] + ch * v[i];
            sv[i] = v[i] + ch * acc;
            f[i] = 0.0;
        }
    }
}

multiversion! {
    /// A middle RK4 stage of weight wt: (dq, dv) += wt (sv, f w); the next stage state
    /// y0 + ch (sv, f w) into (sq, sv); f = 0.
    fn rk4_middle(q: &[f64], v: &[f64], f: &mut [f64], w: &[f64], dq: &mut [f64], dv: &mut [f64], sq: &mut [f64], sv: &mut [f64], wt: f64, ch: f64) {
        let n = q.len();
        let (v, f, w, dq, dv, sq, sv) = (&v[..n], &mut f[..n], &w[..n], &mut dq[..n], &mut dv[..n], &mut sq[..n], &mut sv[..n]);
        for i in 0..n {
            let (acc, vs) = (f[i] * w[i], sv[i]);
            dq[i] += wt * vs;
            dv[i] += wt * acc;
            sq[i] = q[i] + ch * vs;
            sv[i] = v[i] + ch * acc;
            f[i] = 0.0;
        }
    }
}

multiversion! {
    /// RK4's last stage of weight wt and the update: (dq, dv) += wt (sv, f w);
    /// (q, v) += h6 (dq, dv); f = 0.
    fn rk4_last(q: &mut [f64], v: &mut [f64], f: &mut [f64], w: &[f64], dq: &mut [f64], dv: &mut [f64], sv: &[f64], wt: f64, h6: f64) {
        let n = q.len();
        let (v, f, w, dq, dv, sv) = (&mut v[..n], &mut f[..n], &w[..n], &mut dq[..n], &mut dv[..n], &sv[..n]);
        for i in 0..n {
            let acc = f[i] * w[i];
            dq[i] += wt * sv[i];
            dv[i] += wt * acc;
            q[i] += h6 * dq[i];
            v[i] += h6 * dv[i];
            f[i] = 0.0;
        }
    }
}
