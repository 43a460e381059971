//! A particle's real neighbours in one group, collected over all its cell spans and gathered
//! into contiguous arrays, so the pair physics after it is a branch-free map over slots that
//! the compiler turns into SIMD code, and its sums are taken in fixed-width lanes.
//!
//! Why not per span: in 2D a span (a row of three cells) holds about seven real neighbours,
//! fewer than one vector of eight; collected over the spans there are 20 in 2D and about 90
//! in 3D. Why lanes: a float sum in one accumulator is a serial chain the compiler may not
//! reorder; eight accumulators (slot k goes to lane k mod 8), added in a fixed tree at the
//! end, give the same result whatever the thread count, and vectorise.

use super::forces::ALMOSTZERO;
use super::isa::Isa;

/// Candidates distance-tested per block ([`Slots::append`]); a block's real neighbours go to
/// a stack buffer of this size ([`Near`]).
pub const BLOCK: usize = 64;

/// Slots of one batch. A batch is flushed (its physics run) when a block of candidates
/// might not fit, so it holds between `BATCH - BLOCK` and `BATCH` neighbours when flushed
/// early.
pub const BATCH: usize = 256;
/// Accumulator lanes of the sums.
pub const LANES: usize = 8;

/// Real neighbours of one particle: index `j` in the group, offset r_ab and r², in candidate
/// order. `CAP` (a power of two) bounds how many one [`Slots::append`] may hold.
pub struct Slots<const CAP: usize> {
    pub n: usize,
    pub j: [u32; CAP],
    pub dx: [f32; CAP],
    pub dy: [f32; CAP],
    pub dz: [f32; CAP],
    pub rr2: [f32; CAP],
}

/// The real neighbours among one block of candidates, block-relative (`j` < BLOCK): what the
/// boundary particles' continuity loop (dbc.rs) visits one by one.
pub type Near = Slots<BLOCK>;

impl<const CAP: usize> Slots<CAP> {
    #[inline(always)]
    pub fn new() -> Self {
        const { assert!(CAP.is_power_of_two() && CAP >= BLOCK) };
        let z = [0.0f32; CAP];
        Slots { n: 0, j: [0; CAP], dx: z, dy: z, dz: z, rr2: z }
    }

    /// Distance pre-pass over candidates `base + k` (k < BLOCK) at `xs[k], ys[k], zs[k]`,
    /// relative to `(x, y, z)`, appending the real ones (inside 2h, not the particle itself).
    /// Needs room for the whole block: n + BLOCK ≤ CAP.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    /// The instruction set: AVX-512 where the build target has it, else AVX2 where the
    /// instance `I` has it ([`super::isa`]), else one candidate at a time.
    pub fn append<I: Isa, const D3: bool>(&mut self, x: f32, y: f32, z: f32, base: usize, xs: &[f32], ys: &[f32], zs: &[f32], ks2: f32) {
        #[cfg(all(target_arch = "x86_64", target_feature = "avx512f"))]
        return self.append_avx512::<D3>(x, y, z, base, xs, ys, zs, ks2);
        #[cfg(all(target_arch = "x86_64", not(target_feature = "avx512f")))]
        if I::AVX2 {
            // SAFETY: `I::AVX2` instances run only on CPUs with AVX2, inside a function
            // compiled with it (`Isa::run`), or are built for a target that has it.
            return unsafe { self.append_avx2::<D3>(x, y, z, base, xs, ys, zs, ks2) };
        }
        #[cfg(not(all(target_arch = "x86_64", target_feature = "avx512f")))]
        self.append_scalar::<D3>(x, y, z, base, xs, ys, zs, ks2);
    }

    /// [`Slots::append`] one candidate at a time. Branch-free: every candidate is written to
    /// slot `n` and `n` advances only for a real neighbour; whether a candidate is inside 2h
    /// is close to a coin toss in the sorted order, so a branch here would mispredict about
    /// once per real neighbour.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn append_scalar<const D3: bool>(&mut self, x: f32, y: f32, z: f32, base: usize, xs: &[f32], ys: &[f32], zs: &[f32], ks2: f32) {
        let m = xs.len().min(BLOCK);
        assert!(self.n + m <= CAP);
        let (xs, ys, zs) = (&xs[..m], &ys[..m], &zs[..m]);
        let mut n = self.n;
        for k in 0..m {
            let dx = x - xs[k];
            let dy = if D3 { y - ys[k] } else { 0.0 };
            let dz = z - zs[k];
            let rr2 = dx * dx + dy * dy + dz * dz;
            // n < CAP (asserted room for the block): the mask never changes the index, it
            // only lets the compiler drop the bounds checks.
            let s = n & (CAP - 1);
            self.j[s] = (base + k) as u32;
            self.dx[s] = dx;
            if D3 {
                self.dy[s] = dy;
            }
            self.dz[s] = dz;
            self.rr2[s] = rr2;
            n += (rr2 <= ks2 && rr2 >= ALMOSTZERO) as usize;
        }
        self.n = n;
    }

    /// [`Slots::append`] 16 candidates at a time with AVX-512's compress-store, which writes
    /// the real ones contiguously at slot n: the same slots, in the same order, with the same
    /// arithmetic (no fused multiply-add) as [`Slots::append_scalar`]. Built when the target
    /// has AVX-512 (`.cargo/config.toml` builds for the host CPU).
    #[cfg(all(target_arch = "x86_64", target_feature = "avx512f"))]
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn append_avx512<const D3: bool>(&mut self, x: f32, y: f32, z: f32, base: usize, xs: &[f32], ys: &[f32], zs: &[f32], ks2: f32) {
        use std::arch::x86_64::*;
        let m = xs.len().min(BLOCK);
        assert!(self.n + m <= CAP && zs.len() >= m && (!D3 || ys.len() >= m));
        let mut n = self.n;
        let mut k = 0;
        // SAFETY: this is compiled only for targets with AVX-512F (the cfg above), so the
        // intrinsics are available. The masked loads read only lanes k..m of slices at least m
        // long; the compress-stores write popcount(real) ≤ m − k slots from n, and n + m ≤ CAP
        // (asserted above).
        unsafe {
            let (px, py, pz) = (_mm512_set1_ps(x), _mm512_set1_ps(y), _mm512_set1_ps(z));
            let (lim, tiny) = (_mm512_set1_ps(ks2), _mm512_set1_ps(ALMOSTZERO));
            let iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
            while k < m {
                let rem = m - k;
                let lanes: __mmask16 = if rem >= 16 { 0xffff } else { ((1u32 << rem) - 1) as u16 };
                let dx = _mm512_sub_ps(px, _mm512_maskz_loadu_ps(lanes, xs.as_ptr().add(k)));
                let dz = _mm512_sub_ps(pz, _mm512_maskz_loadu_ps(lanes, zs.as_ptr().add(k)));
                let (dy, rr2) = if D3 {
                    let dy = _mm512_sub_ps(py, _mm512_maskz_loadu_ps(lanes, ys.as_ptr().add(k)));
                    (dy, _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz)))
                } else {
                    // dx² + 0 + dz² of the scalar path: adding +0 to dx² ≥ 0 is exact.
                    (dx, _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dz, dz)))
                };
                let real = _mm512_mask_cmp_ps_mask::<_CMP_LE_OQ>(lanes, rr2, lim) & _mm512_cmp_ps_mask::<_CMP_GE_OQ>(rr2, tiny);
                let j = _mm512_add_epi32(iota, _mm512_set1_epi32((base + k) as i32));
                _mm512_mask_compressstoreu_epi32(self.j.as_mut_ptr().add(n).cast(), real, j);
                _mm512_mask_compressstoreu_ps(self.dx.as_mut_ptr().add(n).cast(), real, dx);
                if D3 {
                    _mm512_mask_compressstoreu_ps(self.dy.as_mut_ptr().add(n).cast(), real, dy);
                }
                _mm512_mask_compressstoreu_ps(self.dz.as_mut_ptr().add(n).cast(), real, dz);
                _mm512_mask_compressstoreu_ps(self.rr2.as_mut_ptr().add(n).cast(), real, rr2);
                n += real.count_ones() as usize;
                k += 16;
            }
        }
        self.n = n;
    }
}

/// For each 8-bit mask, the lanes whose bit is set, in order, then zeros: the permutation
/// that packs an AVX2 vector's selected lanes to its front (AVX2 has no compress-store).
#[cfg(target_arch = "x86_64")]
static PACK_LANES: [[u32; 8]; 256] = {
    let mut t = [[0u32; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut l, mut k) = (0, 0);
        while l < 8 {
            if m & (1 << l) != 0 {
                t[m][k] = l as u32;
                k += 1;
            }
            l += 1;
        }
        m += 1;
    }
    t
};

impl<const CAP: usize> Slots<CAP> {
    /// [`Slots::append`] 8 candidates at a time with AVX2: a lane permutation from
    /// [`PACK_LANES`] packs the real ones to the front of each vector, which is stored whole
    /// at slot n (the lanes after the real ones are overwritten by the next store or lie past
    /// n). The same slots, order and arithmetic as [`Slots::append_scalar`].
    ///
    /// # Safety
    /// The CPU must have AVX2; for speed, call it from code compiled with AVX2 (the
    /// intrinsics are not inlined elsewhere).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn append_avx2<const D3: bool>(&mut self, x: f32, y: f32, z: f32, base: usize, xs: &[f32], ys: &[f32], zs: &[f32], ks2: f32) {
        use std::arch::x86_64::*;
        let m = xs.len().min(BLOCK);
        assert!(self.n + m <= CAP && zs.len() >= m && (!D3 || ys.len() >= m));
        let mut n = self.n;
        let mut k = 0;
        // SAFETY: the CPU has AVX2 (the caller's contract). Loads: a whole vector
        // at k when k + 8 <= m, else a masked load of lanes k..m, within slices at least m
        // long. Stores: 8 lanes from slot n when n + 8 <= CAP, else through a stack copy of
        // which only the popcount(real) <= m - k real lanes are written, and n + m <= CAP.
        unsafe {
            let (px, py, pz) = (_mm256_set1_ps(x), _mm256_set1_ps(y), _mm256_set1_ps(z));
            let (lim, tiny) = (_mm256_set1_ps(ks2), _mm256_set1_ps(ALMOSTZERO));
            let iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
            while k < m {
                let rem = m - k;
                let lanes = _mm256_cmpgt_epi32(_mm256_set1_epi32(rem.min(8) as i32), iota);
                let load = |v: &[f32]| if rem >= 8 { _mm256_loadu_ps(v.as_ptr().add(k)) } else { _mm256_maskload_ps(v.as_ptr().add(k), lanes) };
                let dx = _mm256_sub_ps(px, load(xs));
                let dz = _mm256_sub_ps(pz, load(zs));
                let (dy, rr2) = if D3 {
                    let dy = _mm256_sub_ps(py, load(ys));
                    (dy, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz)))
                } else {
                    // dx² + 0 + dz² of the scalar path: adding +0 to dx² ≥ 0 is exact.
                    (dx, _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dz, dz)))
                };
                let real = _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(rr2, lim), _mm256_cmp_ps::<_CMP_GE_OQ>(rr2, tiny)), _mm256_castsi256_ps(lanes));
                let bits = _mm256_movemask_ps(real) as usize;
                let perm = _mm256_loadu_si256(PACK_LANES[bits].as_ptr().cast());
                let j = _mm256_permutevar8x32_epi32(_mm256_add_epi32(iota, _mm256_set1_epi32((base + k) as i32)), perm);
                let (dx, dy, dz, rr2) = (_mm256_permutevar8x32_ps(dx, perm), _mm256_permutevar8x32_ps(dy, perm), _mm256_permutevar8x32_ps(dz, perm), _mm256_permutevar8x32_ps(rr2, perm));
                let cnt = bits.count_ones() as usize;
                if n + 8 <= CAP {
                    _mm256_storeu_si256(self.j.as_mut_ptr().add(n).cast(), j);
                    _mm256_storeu_ps(self.dx.as_mut_ptr().add(n), dx);
                    if D3 {
                        _mm256_storeu_ps(self.dy.as_mut_ptr().add(n), dy);
                    }
                    _mm256_storeu_ps(self.dz.as_mut_ptr().add(n), dz);
                    _mm256_storeu_ps(self.rr2.as_mut_ptr().add(n), rr2);
                } else {
                    let (mut tj, mut t) = ([0u32; 8], [[0.0f32; 8]; 4]);
                    _mm256_storeu_si256(tj.as_mut_ptr().cast(), j);
                    for (q, v) in [dx, dy, dz, rr2].into_iter().enumerate() {
                        _mm256_storeu_ps(t[q].as_mut_ptr(), v);
                    }
                    self.j[n..n + cnt].copy_from_slice(&tj[..cnt]);
                    self.dx[n..n + cnt].copy_from_slice(&t[0][..cnt]);
                    if D3 {
                        self.dy[n..n + cnt].copy_from_slice(&t[1][..cnt]);
                    }
                    self.dz[n..n + cnt].copy_from_slice(&t[2][..cnt]);
                    self.rr2[n..n + cnt].copy_from_slice(&t[3][..cnt]);
                }
                n += cnt;
                k += 8;
            }
        }
        self.n = n;
    }
}

impl Near {
    /// The real neighbours among candidates `xs, ys, zs` (at most BLOCK), block-relative.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn fill<I: Isa, const D3: bool>(&mut self, x: f32, y: f32, z: f32, xs: &[f32], ys: &[f32], zs: &[f32], ks2: f32) {
        self.n = 0;
        self.append::<I, D3>(x, y, z, 0, xs, ys, zs, ks2);
    }
}

/// Real neighbours collected over all spans of one group (absolute index `j` in the group)
/// and, after [`Batch::gather`], their fields. Slots n..padded() hold harmless values: zero
/// offset, r² = `pad_rr2`, unit density, zero velocity and pressure.
pub struct Batch {
    pub s: Slots<BATCH>,
    pub vx: [f32; BATCH],
    pub vy: [f32; BATCH],
    pub vz: [f32; BATCH],
    pub rho: [f32; BATCH],
    pub irho: [f32; BATCH],
    pub press: [f32; BATCH],
    pub tens: [f32; BATCH],
}

impl Batch {
    #[inline(always)]
    pub fn new() -> Batch {
        let z = [0.0f32; BATCH];
        Batch { s: Slots::new(), vx: z, vy: z, vz: z, rho: z, irho: z, press: z, tens: z }
    }

    /// Whether another block of candidates may not fit (then flush first).
    #[inline(always)]
    pub fn full(&self) -> bool {
        self.s.n + BLOCK > BATCH
    }

    /// Slots the physics loop runs over: n rounded up to whole lanes.
    #[inline(always)]
    pub fn padded(&self) -> usize {
        self.s.n.div_ceil(LANES) * LANES
    }

    /// Copies the neighbours' fields into the slots and pads to whole lanes. `tens` is read
    /// only when not empty (the cubic kernel's tensile term), `vy` only in 3D.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn gather<const D3: bool>(&mut self, vx: &[f32], vy: &[f32], vz: &[f32], rho: &[f32], irho: &[f32], press: &[f32], tens: &[f32], pad_rr2: f32) {
        self.copy::<D3, true>(vx, vy, vz, rho, irho, press, tens, pad_rr2);
    }

    /// [`Batch::gather`] of the velocities and 1/ρ only (density, pressure and the tensile
    /// term are left as they are: a pass that reads them must use `gather`).
    #[inline(always)]
    pub fn gather_vel<const D3: bool>(&mut self, vx: &[f32], vy: &[f32], vz: &[f32], irho: &[f32], pad_rr2: f32) {
        self.copy::<D3, false>(vx, vy, vz, &[], irho, &[], &[], pad_rr2);
    }

    /// `ALL`: also ρ, p and (`tens` not empty) the tensile term.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn copy<const D3: bool, const ALL: bool>(&mut self, vx: &[f32], vy: &[f32], vz: &[f32], rho: &[f32], irho: &[f32], press: &[f32], tens: &[f32], pad_rr2: f32) {
        let tensile = ALL && !tens.is_empty();
        for k in 0..self.s.n {
            let j = self.s.j[k] as usize;
            self.vx[k] = vx[j];
            if D3 {
                self.vy[k] = vy[j];
            }
            self.vz[k] = vz[j];
            self.irho[k] = irho[j];
            if ALL {
                self.rho[k] = rho[j];
                self.press[k] = press[j];
            }
            if tensile {
                self.tens[k] = tens[j];
            }
        }
        for k in self.s.n..self.padded() {
            (self.s.dx[k], self.s.dy[k], self.s.dz[k], self.s.rr2[k]) = (0.0, 0.0, 0.0, pad_rr2);
            (self.vx[k], self.vy[k], self.vz[k], self.irho[k]) = (0.0, 0.0, 0.0, 1.0);
            if ALL {
                (self.rho[k], self.press[k], self.tens[k]) = (1.0, 0.0, 0.0);
            }
        }
    }
}

/// Per-slot results of one batch's physics loop (summed in lanes after it), and the
/// neighbours' stresses τ_b gathered for it (laminar+SPS, multiphase pass 2).
pub struct Contrib {
    pub ace: [[f32; BATCH]; 3],
    pub ar: [f32; BATCH],
    pub delta: [f32; BATCH],
    pub visc: [f32; BATCH],
    pub sh: [[f32; BATCH]; 4],
    pub grad: [[f32; BATCH]; 6],
    pub tau: [[f32; BATCH]; 6],
    /// Slip-mode mDBC walls: each neighbour's mass and tangential velocity.
    pub wall: [[f32; BATCH]; 4],
}

impl Contrib {
    pub fn new() -> Contrib {
        let z = [0.0f32; BATCH];
        Contrib { ace: [z; 3], ar: z, delta: z, visc: z, sh: [z; 4], grad: [z; 6], tau: [z; 6], wall: [z; 4] }
    }
}

/// All-ones words, then zeros: the window [`real_mask`] reads.
static REAL_MASK: [u32; 2 * BATCH] = {
    let mut m = [0u32; 2 * BATCH];
    let mut i = 0;
    while i < BATCH {
        m[i] = u32::MAX;
        i += 1;
    }
    m
};

/// The masks of slots 0..np when n of them are real: all ones for a real slot, 0 for padding.
/// Read from memory, not computed as `s < n`: from the comparison LLVM rebuilt a select and,
/// where the kernel factor divides (the cubic's `/ r`), sank the division into a branch,
/// which kept the cubic's 3D slot loop scalar on AVX2 (issue 17: 2.05 against 0.69 µs per
/// particle-step with Wendland on the 3D dam break).
#[inline(always)]
pub fn real_mask(n: usize, np: usize) -> &'static [u32] {
    &REAL_MASK[BATCH - n..BATCH - n + np]
}

/// `f` in a real slot, +0 in padding (`m` from [`real_mask`]), by a bit mask rather than a
/// branch. Padding slots sit at r² = (2h)², where the kernel factor is finite, so the mask
/// gives exactly the 0 a branch would.
#[inline(always)]
pub fn real_only(f: f32, m: u32) -> f32 {
    f32::from_bits(f.to_bits() & m)
}

/// Σ x over slots 0..np (np a multiple of LANES), in lanes added in a fixed tree.
#[inline(always)]
pub fn lane_sum(x: &[f32], np: usize) -> f32 {
    let mut s = [0.0f32; LANES];
    for c in x[..np].chunks_exact(LANES) {
        for l in 0..LANES {
            s[l] += c[l];
        }
    }
    ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]))
}

/// max(x) over slots 0..np (np a multiple of LANES), and 0.
#[inline(always)]
pub fn lane_max(x: &[f32], np: usize) -> f32 {
    let mut s = [0.0f32; LANES];
    for c in x[..np].chunks_exact(LANES) {
        for l in 0..LANES {
            s[l] = s[l].max(c[l]);
        }
    }
    s.iter().copied().fold(0.0, f32::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::isa::Base;

    #[test]
    fn batch_keeps_the_real_neighbours_in_order_across_blocks() {
        let mut b = Batch::new();
        let xs: Vec<f32> = (0..100).map(|k| k as f32 * 0.1).collect();
        let zero = vec![0.0f32; 100];
        // Particle at x = 2.0, support² 1.0: real neighbours are x in [1.0, 3.0] but not itself.
        for b0 in (0..100).step_by(BLOCK) {
            let b1 = (b0 + BLOCK).min(100);
            b.s.append::<Base, false>(2.0, 0.0, 0.0, b0, &xs[b0..b1], &xs[b0..b1], &zero[b0..b1], 1.0 + 1e-5);
        }
        let got: Vec<u32> = b.s.j[..b.s.n].to_vec();
        assert_eq!(got, (10..=30).filter(|&k| k != 20).collect::<Vec<u32>>());
        b.gather::<false>(&xs, &xs, &zero, &xs, &xs, &xs, &[], 1.0);
        assert_eq!(b.padded(), 24);
        let n = b.s.n;
        assert_eq!((b.s.rr2[n], b.rho[n], b.s.dx[n]), (1.0, 1.0, 0.0), "padding slots are harmless");
        assert_eq!(b.vx[0], xs[10]);
    }

    /// The append built for this target (AVX-512 where available) keeps the same slots as
    /// the scalar one, bit for bit, in 2D and 3D, for blocks of every length up to BLOCK.
    #[test]
    fn append_matches_the_scalar_append() {
        let mut seed = 12345u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1u32 << 24) as f32
        };
        let p: Vec<[f32; 3]> = (0..200).map(|_| [rnd(), rnd(), rnd()]).collect();
        let (xs, ys, zs): (Vec<f32>, Vec<f32>, Vec<f32>) = (p.iter().map(|q| q[0]).collect(), p.iter().map(|q| q[1]).collect(), p.iter().map(|q| q[2]).collect());
        let same = |u: &[f32], v: &[f32]| u.iter().zip(v).all(|(s, t)| s.to_bits() == t.to_bits());
        let mut total = 0;
        // Variant 0: the append this build's baseline instance runs; 1: the AVX2 one called
        // directly, where the CPU has AVX2 (what the run-time AVX2 instance runs).
        #[cfg(target_arch = "x86_64")]
        let variants = if std::arch::is_x86_feature_detected!("avx2") { 2 } else { 1 };
        #[cfg(not(target_arch = "x86_64"))]
        let variants = 1;
        for (len, variant) in (1..=BLOCK).flat_map(|l| (0..variants).map(move |v| (l, v))) {
            for d3 in [false, true] {
                let (mut a, mut b) = (Slots::<BATCH>::new(), Slots::<BATCH>::new());
                for b0 in (0..200 - BLOCK).step_by(len) {
                    if a.n + BLOCK > BATCH {
                        (a.n, b.n) = (0, 0);
                    }
                    let r = b0..b0 + len;
                    let (x, y, z) = (xs[0], if d3 { ys[0] } else { 0.0 }, zs[0]);
                    let ys = if d3 { &ys[r.clone()] } else { &xs[r.clone()] };
                    let (xr, zr) = (&xs[r.clone()], &zs[r.clone()]);
                    match (variant, d3) {
                        (0, true) => a.append::<Base, true>(x, y, z, b0, xr, ys, zr, 0.09),
                        (0, false) => a.append::<Base, false>(x, y, z, b0, xr, ys, zr, 0.09),
                        // SAFETY: variant 1 runs only where the CPU has AVX2 (above).
                        #[cfg(target_arch = "x86_64")]
                        (_, true) => unsafe { a.append_avx2::<true>(x, y, z, b0, xr, ys, zr, 0.09) },
                        #[cfg(target_arch = "x86_64")]
                        (_, false) => unsafe { a.append_avx2::<false>(x, y, z, b0, xr, ys, zr, 0.09) },
                        #[cfg(not(target_arch = "x86_64"))]
                        _ => unreachable!(),
                    }
                    if d3 {
                        b.append_scalar::<true>(x, y, z, b0, xr, ys, zr, 0.09);
                    } else {
                        b.append_scalar::<false>(x, y, z, b0, xr, ys, zr, 0.09);
                    }
                    let n = a.n;
                    assert_eq!(n, b.n, "len {len} 3D {d3} variant {variant}");
                    assert_eq!(a.j[..n], b.j[..n]);
                    assert!(same(&a.dx[..n], &b.dx[..n]) && same(&a.dz[..n], &b.dz[..n]) && same(&a.rr2[..n], &b.rr2[..n]));
                    assert!(!d3 || same(&a.dy[..n], &b.dy[..n]));
                    total += n;
                }
            }
        }
        assert!(total > 5_000, "the test saw {total} neighbours");
        // The end of a full slot array, where the AVX2 path cannot store a whole vector.
        #[cfg(target_arch = "x86_64")]
        if variants == 2 {
            let (mut a, mut b) = (Near::new(), Near::new());
            (a.n, b.n) = (58, 58);
            let near: Vec<f32> = (0..6).map(|k| 0.01 * (k + 1) as f32).collect();
            // SAFETY: the CPU has AVX2 (variants == 2).
            unsafe { a.append_avx2::<false>(0.0, 0.0, 0.0, 7, &near, &near, &near, 0.09) };
            b.append_scalar::<false>(0.0, 0.0, 0.0, 7, &near, &near, &near, 0.09);
            assert_eq!((a.n, &a.j[58..]), (64, &b.j[58..]));
            assert!(same(&a.rr2[58..], &b.rr2[58..]));
        }
    }

    #[test]
    fn lane_sums_add_every_slot() {
        let x: Vec<f32> = (0..32).map(|k| k as f32).collect();
        assert_eq!(lane_sum(&x, 32), (0..32).sum::<i32>() as f32);
        assert_eq!(lane_sum(&x, 16), (0..16).sum::<i32>() as f32);
        assert_eq!(lane_max(&x, 24), 23.0);
        assert_eq!(lane_max(&[-1.0; 8], 8), 0.0);
    }
}
