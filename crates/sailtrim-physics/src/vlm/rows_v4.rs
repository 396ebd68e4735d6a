//! The row kernels of [`super::rows`] written out in AVX-512 for the
//! processors that have it: the same arithmetic, with the square roots and
//! divisions replaced by the 14-bit estimates `vrsqrt14pd`/`vrcp14pd` and two
//! Newton steps each (2⁻¹⁴ → 2⁻²⁸ → 2⁻⁵⁶ relative error, a few ulp after
//! rounding). The double-precision divider is what bounds the autovectorised
//! rows: profiled on the 2-core dev Xeon, a 512-bit `vsqrtpd`/`vdivpd` costs
//! about 45 cycles, and the cored kernel has ten of them per eight horseshoes; the
//! estimates and Newton steps run on the multiply–add ports instead.
//!
//! Lanes that the scalar kernels mask (a point on a leg or on the bound line)
//! are masked here by the same tests, by blends, so an estimate of `1/0` in
//! a masked lane never reaches the output. The last `n mod 8` horseshoes go
//! through the scalar kernels. Checked against [`super::kernel`] in
//! `rows.rs`'s tests, on every instruction set the processor has.

#[cfg(target_arch = "x86_64")]
pub(super) use imp::rows;

#[cfg(target_arch = "x86_64")]
mod imp {
    use core::arch::x86_64::{__m512d, __mmask8, _CMP_GT_OQ};

    use pulp::x86::V4;
    use pulp::{Simd, WithSimd};

    use super::super::rows::{Form, INV_FOUR_PI, Kernel, Out, cored, exact};

    /// Runs one row (a kernel's horseshoes seen from its point) in AVX-512.
    pub(in crate::vlm) fn rows(simd: V4, kernel: Kernel<'_>, out: Out<'_>) {
        Simd::vectorize(simd, Rows { simd, kernel, out });
    }

    struct Rows<'a> {
        simd: V4,
        kernel: Kernel<'a>,
        out: Out<'a>,
    }

    /// Eight lanes, and the operations the kernels use.
    #[derive(Clone, Copy)]
    struct Lanes(V4);

    impl Lanes {
        #[inline(always)]
        fn splat(self, x: f64) -> __m512d {
            self.0.avx512f._mm512_set1_pd(x)
        }
        #[inline(always)]
        fn load(self, x: &[f64; 8]) -> __m512d {
            bytemuck::cast(*x)
        }
        #[inline(always)]
        fn add(self, a: __m512d, b: __m512d) -> __m512d {
            self.0.avx512f._mm512_add_pd(a, b)
        }
        #[inline(always)]
        fn sub(self, a: __m512d, b: __m512d) -> __m512d {
            self.0.avx512f._mm512_sub_pd(a, b)
        }
        #[inline(always)]
        fn mul(self, a: __m512d, b: __m512d) -> __m512d {
            self.0.avx512f._mm512_mul_pd(a, b)
        }
        /// `a·b + c`.
        #[inline(always)]
        fn fma(self, a: __m512d, b: __m512d, c: __m512d) -> __m512d {
            self.0.avx512f._mm512_fmadd_pd(a, b, c)
        }
        /// `c − a·b`.
        #[inline(always)]
        fn fnma(self, a: __m512d, b: __m512d, c: __m512d) -> __m512d {
            self.0.avx512f._mm512_fnmadd_pd(a, b, c)
        }
        #[inline(always)]
        fn gt(self, a: __m512d, b: __m512d) -> __mmask8 {
            self.0.avx512f._mm512_cmp_pd_mask::<_CMP_GT_OQ>(a, b)
        }
        /// `if m { a } else { b }`, per lane.
        #[inline(always)]
        fn select(self, m: __mmask8, a: __m512d, b: __m512d) -> __m512d {
            self.0.avx512f._mm512_mask_blend_pd(m, b, a)
        }
        #[inline(always)]
        fn dot(self, a: [__m512d; 3], b: [__m512d; 3]) -> __m512d {
            self.fma(a[0], b[0], self.fma(a[1], b[1], self.mul(a[2], b[2])))
        }
        /// `1/√x` (x > 0 and finite; other lanes must be masked by the caller).
        #[inline(always)]
        fn rsqrt(self, x: __m512d) -> __m512d {
            let half_x = self.mul(x, self.splat(0.5));
            let three_halves = self.splat(1.5);
            let mut y = self.0.avx512f._mm512_rsqrt14_pd(x);
            for _ in 0..2 {
                // y·(3/2 − x/2·y²)
                y = self.mul(y, self.fnma(self.mul(half_x, y), y, three_halves));
            }
            y
        }
        /// `1/x` (x ≠ 0 and finite; other lanes must be masked by the caller).
        #[inline(always)]
        fn recip(self, x: __m512d) -> __m512d {
            let two = self.splat(2.0);
            let mut y = self.0.avx512f._mm512_rcp14_pd(x);
            for _ in 0..2 {
                // y·(2 − x·y)
                y = self.mul(y, self.fnma(x, y, two));
            }
            y
        }
    }

    impl WithSimd for Rows<'_> {
        type Output = ();

        #[inline(always)]
        fn with_simd<S: Simd>(self, _: S) -> Self::Output {
            let l = Lanes(self.simd);
            let Kernel { p, a, b, form, .. } = self.kernel;
            let n = a[0].len();
            let whole = n - n % 8;
            let corners = [
                chunks(a[0], whole),
                chunks(a[1], whole),
                chunks(a[2], whole),
                chunks(b[0], whole),
                chunks(b[1], whole),
                chunks(b[2], whole),
            ];
            let pv = [l.splat(p[0]), l.splat(p[1]), l.splat(p[2])];
            let mut write = Writer { l, out: self.out };
            match form {
                Form::Exact { eps2, cross_eps } => {
                    let (eps2v, crossv) = (chunks(eps2, whole), chunks(cross_eps, whole));
                    for c in 0..whole / 8 {
                        let (ra, rb) = offsets(l, pv, &corners, c);
                        let v = exact8(l, ra, rb, l.load(&eps2v[c]), l.load(&crossv[c]));
                        write.lanes(c, v);
                    }
                    for j in whole..n {
                        write.one(j, exact(p, a, b, eps2[j], cross_eps[j], j));
                    }
                }
                Form::Cored { core4 } => {
                    for (c, c4) in chunks(core4, whole).iter().enumerate() {
                        let (ra, rb) = offsets(l, pv, &corners, c);
                        write.lanes(c, cored8(l, ra, rb, l.load(c4)));
                    }
                    for (j, &c4) in core4.iter().enumerate().skip(whole) {
                        write.one(j, cored(p, a, b, c4, j));
                    }
                }
            }
        }
    }

    /// The horseshoes of chunk `c` seen from the point `p`: the offsets of
    /// their corners `a` and `b` (closures here would not be inlined into
    /// the AVX-512 function, and each intrinsic would become a call).
    #[inline(always)]
    fn offsets(
        l: Lanes,
        p: [__m512d; 3],
        corners: &[&[[f64; 8]]; 6],
        c: usize,
    ) -> ([__m512d; 3], [__m512d; 3]) {
        let [ax, ay, az, bx, by, bz] = corners;
        (
            [
                l.sub(p[0], l.load(&ax[c])),
                l.sub(p[1], l.load(&ay[c])),
                l.sub(p[2], l.load(&az[c])),
            ],
            [
                l.sub(p[0], l.load(&bx[c])),
                l.sub(p[1], l.load(&by[c])),
                l.sub(p[2], l.load(&bz[c])),
            ],
        )
    }

    /// The first `whole` values of `s` (a multiple of 8) as arrays of eight.
    #[inline(always)]
    fn chunks(s: &[f64], whole: usize) -> &[[f64; 8]] {
        pulp::as_arrays::<8, f64>(&s[..whole]).0
    }

    /// Where a row's velocities go: as normal wash or as three components.
    struct Writer<'a> {
        l: Lanes,
        out: Out<'a>,
    }

    impl Writer<'_> {
        #[inline(always)]
        fn lanes(&mut self, c: usize, [u, v, w]: [__m512d; 3]) {
            let l = self.l;
            match &mut self.out {
                Out::Normal(nrm, wash) => {
                    let s = l.splat(INV_FOUR_PI);
                    let n = [
                        l.mul(l.splat(nrm[0]), s),
                        l.mul(l.splat(nrm[1]), s),
                        l.mul(l.splat(nrm[2]), s),
                    ];
                    store(wash, c, l.dot([u, v, w], n));
                }
                Out::Velocity(inv_beta, [ou, ov, ow]) => {
                    let s = l.splat(INV_FOUR_PI);
                    store(ou, c, l.mul(u, l.mul(s, l.splat(*inv_beta))));
                    store(ov, c, l.mul(v, s));
                    store(ow, c, l.mul(w, s));
                }
            }
        }

        #[inline(always)]
        fn one(&mut self, j: usize, [u, v, w]: [f64; 3]) {
            match &mut self.out {
                Out::Normal(nrm, wash) => wash[j] = u * nrm[0] + v * nrm[1] + w * nrm[2],
                Out::Velocity(inv_beta, [ou, ov, ow]) => {
                    ou[j] = u * *inv_beta;
                    ov[j] = v;
                    ow[j] = w;
                }
            }
        }
    }

    /// Lanes `x` into chunk `c` of `dst`.
    #[inline(always)]
    fn store(dst: &mut [f64], c: usize, x: __m512d) {
        let d: [f64; 8] = bytemuck::cast(x);
        dst[8 * c..8 * c + 8].copy_from_slice(&d);
    }

    /// `a × b`.
    #[inline(always)]
    fn cross(l: Lanes, a: [__m512d; 3], b: [__m512d; 3]) -> [__m512d; 3] {
        [
            l.fnma(a[2], b[1], l.mul(a[1], b[2])),
            l.fnma(a[0], b[2], l.mul(a[2], b[0])),
            l.fnma(a[1], b[0], l.mul(a[0], b[1])),
        ]
    }

    /// [`exact`] on eight horseshoes, times 4π.
    #[inline(always)]
    fn exact8(
        l: Lanes,
        ra: [__m512d; 3],
        rb: [__m512d; 3],
        eps2: __m512d,
        cross_eps: __m512d,
    ) -> [__m512d; 3] {
        let zero = l.splat(0.0);
        let one = l.splat(1.0);
        let asq = l.dot(ra, ra);
        let bsq = l.dot(rb, rb);
        let (ia, ib) = (l.rsqrt(asq), l.rsqrt(bsq));
        let (na, nb) = (l.mul(asq, ia), l.mul(bsq, ib));
        let c = cross(l, ra, rb);
        let cross2 = l.dot(c, c);
        let dot = l.dot(ra, rb);
        let perp_a = l.fma(ra[1], ra[1], l.mul(ra[2], ra[2]));
        let perp_b = l.fma(rb[1], rb[1], l.mul(rb[2], rb[2]));
        let bound_ok = l.gt(cross2, cross_eps);
        let leg_a_ok = l.gt(perp_a, eps2);
        let leg_b_ok = l.gt(perp_b, eps2);
        // (|a| + |b|) / (|a||b|(|a||b| + a·b)), (|a| + a_x)/(|a|·perp_a), …
        let d_bound = l.select(bound_ok, l.fma(na, nb, dot), one);
        let fbound = l.mul(l.mul(l.add(na, nb), l.mul(ia, ib)), l.recip(d_bound));
        let fbound = l.select(bound_ok, fbound, zero);
        let fa = l.mul(
            l.mul(l.add(na, ra[0]), ia),
            l.recip(l.select(leg_a_ok, perp_a, one)),
        );
        let fa = l.select(leg_a_ok, fa, zero);
        let fb = l.mul(
            l.mul(l.add(nb, rb[0]), ib),
            l.recip(l.select(leg_b_ok, perp_b, one)),
        );
        let fb = l.select(leg_b_ok, fb, zero);
        legs(l, c, fbound, ra, fa, rb, fb)
    }

    /// The bound segment's `c·f_bound` plus the two trailing legs along +x.
    #[inline(always)]
    fn legs(
        l: Lanes,
        c: [__m512d; 3],
        fbound: __m512d,
        ra: [__m512d; 3],
        fa: __m512d,
        rb: [__m512d; 3],
        fb: __m512d,
    ) -> [__m512d; 3] {
        [
            l.mul(c[0], fbound),
            l.fma(ra[2], fa, l.fnma(rb[2], fb, l.mul(c[1], fbound))),
            l.fnma(ra[1], fa, l.fma(rb[1], fb, l.mul(c[2], fbound))),
        ]
    }

    /// `(x² + c⁴)^(−1/4) = √(1/√(x² + c⁴))`.
    #[inline(always)]
    fn quarter(l: Lanes, x: __m512d, c4: __m512d) -> __m512d {
        let r = l.rsqrt(l.fma(x, x, c4));
        l.mul(r, l.rsqrt(r))
    }

    /// [`cored`] on eight horseshoes, times 4π.
    #[inline(always)]
    fn cored8(l: Lanes, ra: [__m512d; 3], rb: [__m512d; 3], c4: __m512d) -> [__m512d; 3] {
        let zero = l.splat(0.0);
        let one = l.splat(1.0);
        let asq = l.dot(ra, ra);
        let bsq = l.dot(rb, rb);
        let c = cross(l, ra, rb);
        let cross2 = l.dot(c, c);
        let adb = l.dot(ra, rb);
        let lsq = l.fnma(l.splat(2.0), adb, l.add(asq, bsq));
        let t = l.fma(
            l.sub(bsq, adb),
            quarter(l, bsq, c4),
            l.mul(l.sub(asq, adb), quarter(l, asq, c4)),
        );
        let denominator = l.fma(l.mul(lsq, lsq), c4, l.mul(cross2, cross2));
        let bound_ok = l.gt(cross2, zero);
        let t = l.mul(t, l.rsqrt(l.select(bound_ok, denominator, one)));
        let t = l.select(bound_ok, t, zero);
        let perp_a = l.fma(ra[1], ra[1], l.mul(ra[2], ra[2]));
        let perp_b = l.fma(rb[1], rb[1], l.mul(rb[2], rb[2]));
        let a_ok = l.gt(asq, zero);
        let b_ok = l.gt(bsq, zero);
        let ia = l.rsqrt(l.select(a_ok, asq, one));
        let ib = l.rsqrt(l.select(b_ok, bsq, one));
        let fa = l.mul(l.fma(ra[0], ia, one), l.rsqrt(l.fma(perp_a, perp_a, c4)));
        let fa = l.select(a_ok, fa, zero);
        let fb = l.mul(l.fma(rb[0], ib, one), l.rsqrt(l.fma(perp_b, perp_b, c4)));
        let fb = l.select(b_ok, fb, zero);
        legs(l, c, t, ra, fa, rb, fb)
    }
}
