//! The particles one measurement looks at (the water, or the slide), measured in the x-z plane,
//! and the spray filter that keeps isolated particles out of extremes.

use super::super::measure::Grid;

/// Particles of one selection: position, full velocity, mass. The measurements read x and z
/// only; y is kept for the spray filter.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Cloud {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    /// All three components: in 3D the speed |v| is the particle's, not that of its x-z projection.
    pub vel: Vec<[f64; 3]>,
    pub mass: Vec<f64>,
}

impl Cloud {
    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    pub fn push(&mut self, [x, y, z]: [f64; 3], vel: [f64; 3], mass: f64) {
        self.x.push(x);
        self.y.push(y);
        self.z.push(z);
        self.vel.push(vel);
        self.mass.push(mass);
    }

    /// Particles at x-z points, at rest, of mass 1 (tests).
    #[cfg(test)]
    pub fn at(points: &[(f64, f64)]) -> Cloud {
        let mut c = Cloud::default();
        for &(x, z) in points {
            c.push([x, 0.0, z], [0.0; 3], 1.0);
        }
        c
    }
}

/// Spray filter: `true` for the particles with at least `min_others` other particles of the same
/// cloud within `radius`. A drop thrown ahead of the front or up the slope has none and would
/// otherwise set the extreme on its own. The distance is the real one, in 3D too (projected
/// onto x-z, a spanwise line of drops would look like a body of water). `min_others` 0 keeps
/// every particle.
pub fn supported(c: &Cloud, radius: f64, min_others: usize) -> Vec<bool> {
    if min_others == 0 {
        return vec![true; c.len()];
    }
    let pos: Vec<[f64; 3]> = (0..c.len()).map(|i| [c.x[i], c.y[i], c.z[i]]).collect();
    let all: Vec<usize> = (0..c.len()).collect();
    let grid = Grid::new(&pos, &all, radius);
    let r2 = radius * radius;
    (0..c.len())
        .map(|i| {
            let mut n = 0usize;
            grid.around(&pos[i], |j| {
                if j != i {
                    let d = [c.x[j] - c.x[i], c.y[j] - c.y[i], c.z[j] - c.z[i]];
                    if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= r2 {
                        n += 1;
                    }
                }
            });
            n >= min_others
        })
        .collect()
}

/// Connected-body filter: `true` for the particles of the largest cluster of the cloud, two
/// particles being linked when they are within `radius` (the real distance, as in
/// [`supported`]). A sheet running up a slope stays linked to the water it came from; spray and
/// the blobs a breaking sheet throws off, however many particles each holds, are not. Ties in
/// size go to the cluster of the lowest particle index.
pub fn body(c: &Cloud, radius: f64) -> Vec<bool> {
    let n = c.len();
    let pos: Vec<[f64; 3]> = (0..n).map(|i| [c.x[i], c.y[i], c.z[i]]).collect();
    let all: Vec<usize> = (0..n).collect();
    let grid = Grid::new(&pos, &all, radius);
    let r2 = radius * radius;
    // Union-find with path halving; the root of a cluster is its smallest index.
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for i in 0..n {
        grid.around(&pos[i], |j| {
            if j > i {
                let d = [c.x[j] - c.x[i], c.y[j] - c.y[i], c.z[j] - c.z[i]];
                if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= r2 {
                    let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                    if a != b {
                        parent[a.max(b)] = a.min(b);
                    }
                }
            }
        });
    }
    let roots: Vec<usize> = (0..n).map(|i| root(&mut parent, i)).collect();
    let mut size = vec![0usize; n];
    for &r in &roots {
        size[r] += 1;
    }
    // max_by_key keeps the last of equal maxima: scan from the top so the lowest root wins.
    let Some(big) = (0..n).rev().max_by_key(|&r| size[r]) else { return Vec::new() };
    roots.iter().map(|&r| r == big).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isolated_particles_are_not_supported() {
        // A 3x3 block at spacing 1, a pair 10 away, a lone drop 20 away.
        let mut pts: Vec<(f64, f64)> = (0..9).map(|k| ((k % 3) as f64, (k / 3) as f64)).collect();
        pts.extend([(10.0, 0.0), (10.5, 0.0), (20.0, 5.0)]);
        let c = Cloud::at(&pts);
        let s = supported(&c, 1.5, 2);
        assert!(s[..9].iter().all(|&b| b), "block: every particle has >= 3 neighbours within 1.5");
        assert_eq!(&s[9..], &[false, false, false], "the pair has 1 other each, the drop none");
        let s1 = supported(&c, 1.5, 1);
        assert_eq!(&s1[9..], &[true, true, false]);
        assert!(supported(&c, 1.5, 0).iter().all(|&b| b));
        // Exactly at the radius counts (<=), just past does not.
        let c = Cloud::at(&[(0.0, 0.0), (1.0, 0.0), (-1.0, 0.0)]);
        assert_eq!(supported(&c, 1.0, 2), [true, false, false]);
        // In 3D, drops at one x-z but 2 apart in y are each alone.
        let mut c = Cloud::default();
        for y in [0.0, 2.0, 4.0] {
            c.push([0.0, y, 0.0], [0.0; 3], 1.0);
        }
        assert_eq!(supported(&c, 1.5, 1), [false; 3]);
        assert_eq!(supported(&c, 2.0, 1), [true; 3]);
    }

    #[test]
    fn only_the_largest_connected_cluster_is_the_body() {
        // A 3x3 block at spacing 1 with a one-particle-wide sheet leaving its corner along a
        // diagonal at spacing 1.4 (linked at 1.5), a 4-particle blob and a drop apart from it.
        let mut pts: Vec<(f64, f64)> = (0..9).map(|k| ((k % 3) as f64, (k / 3) as f64)).collect();
        pts.extend((1..=5).map(|k| (2.0 + k as f64, 2.0 + k as f64)));
        pts.extend([(20.0, 0.0), (21.0, 0.0), (20.0, 1.0), (21.0, 1.0), (30.0, 5.0)]);
        let c = Cloud::at(&pts);
        let b = body(&c, 1.5);
        assert!(b[..14].iter().all(|&x| x), "block and sheet are one body: {b:?}");
        assert!(b[14..].iter().all(|&x| !x), "the blob and the drop are not");
        // The neighbour-count filter keeps the blob (3 others each) and drops the sheet's tip.
        let s = supported(&c, 1.5, 2);
        assert!(s[14..18].iter().all(|&x| x) && !s[13]);
        // Just past the link distance the sheet comes off the block.
        let b = body(&c, 1.4);
        assert!(b[..9].iter().all(|&x| x) && b[9..].iter().all(|&x| !x));
        // Two equal clusters: the one holding the lowest index.
        assert_eq!(body(&Cloud::at(&[(0.0, 0.0), (10.0, 0.0)]), 1.0), [true, false]);
        assert!(body(&Cloud::default(), 1.0).is_empty());
    }
}
