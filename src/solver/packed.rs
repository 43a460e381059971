//! Packed neighbour records of the 2D multiphase passes: what a pair term reads of a
//! neighbour, eight f32 in half a cache line, read with one load per neighbour and transposed
//! into the batch's slot arrays eight neighbours at a time.
//!
//! Why: in the 2D multiphase passes the pair physics is the smaller part of the time. Profiled
//! on the Lituya section at dp 2 (issue 16), gathering each neighbour's fields one array at a
//! time, a load and a store per field and neighbour from as many cache lines as fields, took
//! 29 % of pass 1 (its velocity, density, pressure, and the mass and phase looked up through
//! the phase index) and, with the positions the replay reads again, 60 % of pass 2. A record
//! is one 32-byte load; eight of them are turned into eight slot vectors by the usual 8×8
//! transpose (24 shuffles) and eight stores. Values are copied bit for bit, so results are
//! unchanged. 3D keeps the per-field gather: its records would need nine fields.
//!
//! The records are rebuilt from the hot copy at every interaction, in one layout for pass 1
//! and then, in place, in another for pass 2 (which needs the positions and η instead of
//! density and pressure); [`Layout`] says which a group holds, and each pass checks it. Each
//! group's array ends with a padding record, which the padding slots of a batch point at.

use rayon::prelude::*;

use super::batch::BATCH;
use super::cells;
use super::forces::Hot;
use super::isa::Isa;

/// One particle's record.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C, align(32))]
pub struct Rec(pub [f32; 8]);

/// Which fields a group's records hold.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Layout {
    #[default]
    None,
    /// v_x, v_z, ρ, 1/ρ, p, tensile term (0 without it), mass, phase index as f32 (−1 for a
    /// wall particle).
    Pass1,
    /// x, z, v_x, v_z, 1/ρ, mass, η (0 for a wall particle), 0.
    Pass2,
}

/// Pass 1's padding: zero velocity and pressure, unit density, no mass, a phase no particle has.
const PAD1: Rec = Rec([0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, -2.0]);
/// Pass 2's padding: zero velocity, unit density, no mass, η 1 (finite in the harmonic mean).
/// The positions are overwritten with the padding offsets.
const PAD2: Rec = Rec([0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0]);

/// Pass 1's records of a group from its hot copy: a wall's (`Some(MassBound)`) or fluid
/// particles', whose mass is `phase_mass` of their phase.
pub fn pack_pass1(h: &mut Hot, wall: Option<f32>, phase_mass: &[f32]) {
    let mut rec = std::mem::take(&mut h.rec);
    let n = h.len();
    assert!(wall.is_some() || h.phase.len() == n);
    rec.clear();
    let tens = !h.tens.is_empty();
    let hr = &*h;
    // Slip-mode mDBC walls: each with its own mass and its tangential velocity.
    let slip = wall.is_some() && !h.wmass.is_empty();
    rec.par_extend((0..n).into_par_iter().with_min_len(cells::PAR_MIN).map(|i| {
        let (mass, phase) = match wall {
            Some(_) if slip => (hr.wmass[i], -1.0),
            Some(m) => (m, -1.0),
            None => (phase_mass[hr.phase[i] as usize], hr.phase[i] as f32),
        };
        let (vx, vz) = if slip { (hr.tvx[i], hr.tvz[i]) } else { (hr.vx[i], hr.vz[i]) };
        Rec([vx, vz, hr.rho[i], hr.irho[i], hr.press[i], if tens { hr.tens[i] } else { 0.0 }, mass, phase])
    }));
    rec.push(PAD1);
    (h.rec, h.rec_layout) = (rec, Layout::Pass1);
}

/// Pass 1's records turned into pass 2's, in place: the positions from the hot copy, η from
/// `eta` (empty for a wall).
pub fn to_pass2(h: &mut Hot) {
    assert!(h.rec_layout == Layout::Pass1 && h.rec.len() == h.len() + 1);
    let (x, z, eta) = (&h.x, &h.z, &h.eta);
    let n = h.x.len();
    assert!(eta.is_empty() || eta.len() == n);
    h.rec[..n].par_iter_mut().with_min_len(cells::PAR_MIN).enumerate().for_each(|(i, r)| {
        let p = r.0;
        r.0 = [x[i], z[i], p[0], p[1], p[3], p[6], if eta.is_empty() { 0.0 } else { eta[i] }, 0.0];
    });
    h.rec[n] = PAD2;
    h.rec_layout = Layout::Pass2;
}

/// `cols[f][s] = recs[j[s]].0[f]` for the slots `s < np` (a multiple of 8, at most BATCH).
#[inline(always)]
pub fn gather<I: Isa>(recs: &[Rec], j: &[u32], np: usize, cols: [&mut [f32; BATCH]; 8]) {
    let np = np.min(BATCH).min(j.len());
    #[cfg(target_arch = "x86_64")]
    if I::AVX2 {
        // SAFETY: `I::AVX2` instances run only on CPUs with AVX2, inside a function compiled
        // with it (`Isa::run`), or are built for a target that has it.
        return unsafe { gather_avx2(recs, j, np, cols) };
    }
    #[allow(unreachable_code)]
    gather_scalar(recs, j, np, cols);
}

/// [`gather`] one slot at a time.
#[inline(always)]
pub fn gather_scalar(recs: &[Rec], j: &[u32], np: usize, cols: [&mut [f32; BATCH]; 8]) {
    let [c0, c1, c2, c3, c4, c5, c6, c7] = cols;
    for s in 0..np.min(BATCH).min(j.len()) {
        let r = recs[j[s] as usize].0;
        (c0[s], c1[s], c2[s], c3[s], c4[s], c5[s], c6[s], c7[s]) = (r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7]);
    }
}

/// [`gather`] eight slots at a time: eight aligned record loads, the 8×8 transpose, eight
/// stores.
///
/// # Safety
/// The CPU must have AVX2; call it from code compiled with AVX2 (the intrinsics are not
/// inlined elsewhere).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn gather_avx2(recs: &[Rec], j: &[u32], np: usize, mut cols: [&mut [f32; BATCH]; 8]) {
    use std::arch::x86_64::*;
    let np = np.min(BATCH).min(j.len()) / 8 * 8;
    let mut s = 0;
    // SAFETY: AVX2 is there (the caller's contract). Each load reads one whole `Rec`, found by
    // a checked index and 32-byte aligned by its type; each store writes slots s..s + 8 of a
    // BATCH-long column with s + 8 <= np <= BATCH.
    unsafe {
        while s < np {
            let r: [__m256; 8] = std::array::from_fn(|q| _mm256_load_ps(recs[j[s + q] as usize].0.as_ptr()));
            // Pairs of records interleaved, then quadruples, then the two 128-bit halves.
            let t0 = _mm256_unpacklo_ps(r[0], r[1]);
            let t1 = _mm256_unpackhi_ps(r[0], r[1]);
            let t2 = _mm256_unpacklo_ps(r[2], r[3]);
            let t3 = _mm256_unpackhi_ps(r[2], r[3]);
            let t4 = _mm256_unpacklo_ps(r[4], r[5]);
            let t5 = _mm256_unpackhi_ps(r[4], r[5]);
            let t6 = _mm256_unpacklo_ps(r[6], r[7]);
            let t7 = _mm256_unpackhi_ps(r[6], r[7]);
            let u0 = _mm256_shuffle_ps::<0x44>(t0, t2);
            let u1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
            let u2 = _mm256_shuffle_ps::<0x44>(t1, t3);
            let u3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
            let u4 = _mm256_shuffle_ps::<0x44>(t4, t6);
            let u5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
            let u6 = _mm256_shuffle_ps::<0x44>(t5, t7);
            let u7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
            let c = [
                _mm256_permute2f128_ps::<0x20>(u0, u4),
                _mm256_permute2f128_ps::<0x20>(u1, u5),
                _mm256_permute2f128_ps::<0x20>(u2, u6),
                _mm256_permute2f128_ps::<0x20>(u3, u7),
                _mm256_permute2f128_ps::<0x31>(u0, u4),
                _mm256_permute2f128_ps::<0x31>(u1, u5),
                _mm256_permute2f128_ps::<0x31>(u2, u6),
                _mm256_permute2f128_ps::<0x31>(u3, u7),
            ];
            for (col, v) in cols.iter_mut().zip(c) {
                _mm256_storeu_ps(col.as_mut_ptr().add(s), v);
            }
            s += 8;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(avx2: bool) -> Vec<[f32; BATCH]> {
        let recs: Vec<Rec> = (0..300).map(|i| Rec(std::array::from_fn(|f| (i * 10 + f) as f32))).collect();
        let j: Vec<u32> = (0..BATCH as u32).map(|s| (s * 37 + 11) % 300).collect();
        let mut c = vec![[f32::NAN; BATCH]; 8];
        let [c0, c1, c2, c3, c4, c5, c6, c7] = &mut c[..] else { unreachable!() };
        let cols = [c0, c1, c2, c3, c4, c5, c6, c7];
        if avx2 {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: only called after the CPU reported AVX2; the test's function is not
            // compiled with it, which costs speed, not correctness.
            unsafe {
                gather_avx2(&recs, &j, 40, cols)
            };
        } else {
            gather_scalar(&recs, &j, 40, cols);
        }
        c
    }

    #[test]
    fn every_slot_gets_its_records_fields() {
        let c = run(false);
        for s in 0..40 {
            let i = (s * 37 + 11) % 300;
            for f in 0..8 {
                assert_eq!(c[f][s], (i * 10 + f) as f32, "slot {s} field {f}");
            }
        }
        assert!(c[0][40].is_nan(), "slots past np are left alone");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let v = run(true);
            for f in 0..8 {
                assert_eq!(v[f][..40], c[f][..40], "AVX2 transpose, field {f}");
                assert!(v[f][40].is_nan());
            }
        }
    }
}
