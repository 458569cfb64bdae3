//! POV-Ray's noise: the hash (permutation) table built by the same algorithm
//! from the same seed, the value table, `Noise` and `DNoise` for generators
//! 1 and 2, the solid noise of generator 3, turbulence, and the uniform
//! random table used by cells and crackle — so patterns reproduce POV-Ray's
//! values.

use glam::DVec3;
use rovray_scene::Turbulence;
use std::sync::OnceLock;

/// POV-Ray's noise gradient/value table (267 values).
#[rustfmt::skip]
#[allow(clippy::approx_constant, clippy::excessive_precision)]
const VALUES: [f64; 267] = [
    -1.0, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593,
    0.432334, 0.103685, 0.590539, 0.0286412, 0.46981, -0.84622,
    -0.0734112, -0.304097, -0.40206, -0.210132, -0.919127, 0.652033,
    -0.83151, -0.183948, -0.671107, 0.852476, 0.043595, -0.404532,
    0.75494, -0.335653, 0.618433, 0.605707, 0.708583, -0.477195,
    0.899474, 0.490623, 0.221729, -0.400381, -0.853727, -0.932586,
    0.659113, 0.961303, 0.325948, -0.750851, 0.842466, 0.734401,
    -0.649866, 0.394491, -0.466056, -0.434073, 0.109026, 0.0847028,
    -0.738857, 0.241505, 0.16228, -0.71426, -0.883665, -0.150408,
    -0.90396, -0.686549, -0.785214, 0.488548, 0.0246433, 0.142473,
    -0.602136, 0.375845, -0.00779736, 0.498955, -0.268147, 0.856382,
    -0.386007, -0.596094, -0.867735, -0.570977, -0.914366, 0.28896,
    0.672206, -0.233783, 0.94815, 0.895262, 0.343252, -0.173388,
    -0.767971, -0.314748, 0.824308, -0.342092, 0.721431, -0.24004,
    -0.63653, 0.553277, 0.376272, 0.158984, -0.452659, 0.396323,
    -0.420676, -0.454154, 0.122179, 0.295857, 0.0664225, -0.202075,
    -0.724788, 0.453513, 0.224567, -0.908812, 0.176349, -0.320516,
    -0.697139, 0.742702, -0.900786, 0.471489, -0.133532, 0.119127,
    -0.889769, -0.23183, -0.669673, -0.046891, -0.803433, -0.966735,
    0.475578, -0.652644, 0.0112459, -0.730007, 0.128283, 0.145647,
    -0.619318, 0.272023, 0.392966, 0.646418, -0.0207675, -0.315908,
    0.480797, 0.535668, -0.250172, -0.83093, -0.653773, -0.443809,
    0.119982, -0.897642, 0.89453, 0.165789, 0.633875, -0.886839,
    0.930877, -0.537194, 0.587732, 0.722011, -0.209461, -0.0424659,
    -0.814267, -0.919432, 0.280262, -0.66302, -0.558099, -0.537469,
    -0.598779, 0.929656, -0.170794, -0.537163, 0.312581, 0.959442,
    0.722652, 0.499931, 0.175616, -0.534874, -0.685115, 0.444999,
    0.17171, 0.108202, -0.768704, -0.463828, 0.254231, 0.546014,
    0.869474, 0.875212, -0.944427, 0.130724, -0.110185, 0.312184,
    -0.33138, -0.629206, 0.0606546, 0.722866, -0.0979477, 0.821561,
    0.0931258, -0.972808, 0.0318151, -0.867033, -0.387228, 0.280995,
    -0.218189, -0.539178, -0.427359, -0.602075, 0.311971, 0.277974,
    0.773159, 0.592493, -0.0331884, -0.630854, -0.269947, 0.339132,
    0.581079, 0.209461, -0.317433, -0.284993, 0.181323, 0.341634,
    0.804959, -0.229572, -0.758907, -0.336721, 0.605463, -0.991272,
    -0.0188754, -0.300191, 0.368307, -0.176135, -0.3832, -0.749569,
    0.62356, -0.573938, 0.278309, -0.971313, 0.839994, -0.830686,
    0.439078, 0.66128, 0.694514, 0.0565042, 0.54342, -0.438804,
    -0.0228428, -0.687068, 0.857267, 0.301991, -0.494255, -0.941039,
    0.775509, 0.410575, -0.362081, -0.671534, -0.348379, 0.932433,
    0.886442, 0.868681, -0.225666, -0.062211, -0.0976425, -0.641444,
    -0.848112, 0.724697, 0.473503, 0.998749, 0.174701, 0.559625,
    -0.029099, -0.337392, -0.958129, -0.659785, 0.236042, -0.246937,
    0.659449, -0.027512, 0.821897, -0.226215, 0.0181735, 0.500481,
    -0.420127, -0.427878, 0.566186,
];

/// POV-Ray's linear congruential step.
pub fn lcg(r: i32) -> i32 {
    r.wrapping_mul(1_812_433_253).wrapping_add(12345)
}

/// The 8192-entry hash table (4096 entries, repeated).
pub fn hash_table() -> &'static [u16; 8192] {
    static TABLE: OnceLock<Box<[u16; 8192]>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut h = Box::new([0u16; 8192]);
        for (i, v) in h.iter_mut().take(4096).enumerate() {
            *v = i as u16;
        }
        let mut r = 0i32;
        for i in (0..4096).rev() {
            r = lcg(r);
            let j = ((r >> 16) & 0x7FFF) as usize % 4096;
            h.swap(i, j);
        }
        for i in 0..4096 {
            h[4096 + i] = h[i];
        }
        h
    })
}

fn h(i: usize) -> usize {
    hash_table()[i] as usize
}

/// `Hash3d(a, b, c) = H[H[H[a & 4095] ^ (b & 4095)] ^ (c & 4095)]`.
pub fn hash3d(a: i64, b: i64, c: i64) -> usize {
    h(h(h((a & 4095) as usize) ^ (b & 4095) as usize) ^ (c & 4095) as usize)
}

/// Integer cell, fraction and smooth weights of one coordinate.
struct Axis {
    cell: usize,
    f: f64,
    g: f64,
    s: f64,
    t: f64,
}

fn axis(c: f64) -> Axis {
    let t = if c >= 0.0 {
        c.trunc()
    } else {
        (c - (1.0 - 1e-10)).trunc()
    };
    let cell = ((t as i64 + 10000) & 4095) as usize;
    let f = c - t;
    let s = f * f * (3.0 - 2.0 * f);
    Axis {
        cell,
        f,
        g: f - 1.0,
        s,
        t: 1.0 - s,
    }
}

/// The hash table with indices masked to its size: every index the noise
/// functions build is below 8192 already, so the mask only spares the
/// bounds checks.
fn hasher() -> impl Fn(usize) -> usize {
    let table = hash_table();
    move |i: usize| table[i & 8191] as usize
}

/// One corner term: `w·(V[k]/2 + V[k+1]·dx + V[k+2]·dy + V[k+3]·dz)`, the
/// values `v` starting at `V[k]`.
fn term(v: &[f64], w: f64, d: DVec3) -> f64 {
    w * (v[0] * 0.5 + v[1] * d.x + v[2] * d.y + v[3] * d.z)
}

/// The twelve values from `V[k]` on, `k` the corner's hash (at most 255,
/// so they always exist).
fn values_at(k: usize) -> &'static [f64] {
    &VALUES[k & 255..(k & 255) + 12]
}

/// The raw lattice sum of generators 1 and 2.
fn lattice(p: DVec3) -> f64 {
    let h = hasher();
    let (x, y, z) = (axis(p.x), axis(p.y), axis(p.z));
    let h00 = h(h(x.cell) ^ y.cell);
    let h10 = h(h(x.cell + 1) ^ y.cell);
    let h01 = h(h(x.cell) ^ (y.cell + 1));
    let h11 = h(h(x.cell + 1) ^ (y.cell + 1));
    let (iz, iz1) = (z.cell, z.cell + 1);
    let v = |hash: usize, kz: usize| values_at(h(hash ^ kz));
    term(v(h00, iz), x.t * y.t * z.t, DVec3::new(x.f, y.f, z.f))
        + term(v(h10, iz), x.s * y.t * z.t, DVec3::new(x.g, y.f, z.f))
        + term(v(h01, iz), x.t * y.s * z.t, DVec3::new(x.f, y.g, z.f))
        + term(v(h11, iz), x.s * y.s * z.t, DVec3::new(x.g, y.g, z.f))
        + term(v(h00, iz1), x.t * y.t * z.s, DVec3::new(x.f, y.f, z.g))
        + term(v(h10, iz1), x.s * y.t * z.s, DVec3::new(x.g, y.f, z.g))
        + term(v(h01, iz1), x.t * y.s * z.s, DVec3::new(x.f, y.g, z.g))
        + term(v(h11, iz1), x.s * y.s * z.s, DVec3::new(x.g, y.g, z.g))
}

/// POV-Ray's `Noise()` in [0, 1] for noise generator `gen`.
pub fn noise(p: DVec3, gen: u8) -> f64 {
    match gen {
        1 => (lattice(p) + 0.5).clamp(0.0, 1.0),
        3 => solid_noise(p),
        _ => ((lattice(p) + 1.05242) * 0.48985582).clamp(0.0, 1.0),
    }
}

/// POV-Ray's vector noise `DNoise()` (not offset, not clamped).
pub fn dnoise(p: DVec3) -> DVec3 {
    let h = hasher();
    let (x, y, z) = (axis(p.x), axis(p.y), axis(p.z));
    let h00 = h(h(x.cell) ^ y.cell);
    let h10 = h(h(x.cell + 1) ^ y.cell);
    let h11 = h(h(x.cell + 1) ^ (y.cell + 1));
    let h01 = h(h(x.cell) ^ (y.cell + 1));
    let (iz, iz1) = (z.cell, z.cell + 1);
    // Corners in POV-Ray's order: 000 100 110 010 011 111 101 001.
    let corners = [
        (h00, iz, x.t * y.t * z.t, DVec3::new(x.f, y.f, z.f)),
        (h10, iz, x.s * y.t * z.t, DVec3::new(x.g, y.f, z.f)),
        (h11, iz, x.s * y.s * z.t, DVec3::new(x.g, y.g, z.f)),
        (h01, iz, x.t * y.s * z.t, DVec3::new(x.f, y.g, z.f)),
        (h01, iz1, x.t * y.s * z.s, DVec3::new(x.f, y.g, z.g)),
        (h11, iz1, x.s * y.s * z.s, DVec3::new(x.g, y.g, z.g)),
        (h10, iz1, x.s * y.t * z.s, DVec3::new(x.g, y.f, z.g)),
        (h00, iz1, x.t * y.t * z.s, DVec3::new(x.f, y.f, z.g)),
    ];
    // x and y side by side, each lane in the scalar term's order.
    let mut xy = [0.0f64; 2];
    let mut z = 0.0;
    for (hash, kz, w, d) in corners {
        let k = h(hash ^ kz) & 255;
        let pair = &XY_VALUES[k];
        for lane in 0..2 {
            xy[lane] += w * (pair[0][lane] * 0.5 + pair[1][lane] * d.x + pair[2][lane] * d.y + pair[3][lane] * d.z);
        }
        z += term(&VALUES[k + 8..k + 12], w, d);
    }
    DVec3::new(xy[0], xy[1], z)
}

/// For each hash `k`, the values of the x term (`V[k..k+4]`) and the y term
/// (`V[k+4..k+8]`) paired, so that both terms of a corner take the same
/// two-lane operations.
static XY_VALUES: [[[f64; 2]; 4]; 256] = {
    let mut t = [[[0.0; 2]; 4]; 256];
    let mut k = 0;
    while k < 256 {
        let mut i = 0;
        while i < 4 {
            t[k][i] = [VALUES[k + i], VALUES[k + 4 + i]];
            i += 1;
        }
        k += 1;
    }
    t
};

/// Scalar turbulence (marble, agate, fog, irid).
pub fn turbulence(p: DVec3, t: &Turbulence, gen: u8) -> f64 {
    let first = noise(p, gen);
    let mut v = if gen > 1 {
        (2.0 * first - 0.5).clamp(0.0, 1.0)
    } else {
        first
    };
    let (mut l, mut o) = (t.lambda, t.omega);
    for i in 2..=t.octaves {
        let n = noise(p * l, gen);
        v += o * if gen > 1 { 2.0 * n - 0.5 } else { n };
        if i < t.octaves {
            l *= t.lambda;
            o *= t.omega;
        }
    }
    v
}

/// Vector turbulence (turbulence warps, wood).
pub fn dturbulence(p: DVec3, t: &Turbulence) -> DVec3 {
    let mut r = dnoise(p);
    let (mut l, mut o) = (t.lambda, t.omega);
    for i in 2..=t.octaves {
        r += dnoise(p * l) * o;
        if i < t.octaves {
            l *= t.lambda;
            o *= t.omega;
        }
    }
    r
}

/// Tables of generator 3's solid (Perlin) noise.
struct SolidNoise {
    perm: Vec<usize>,
    grad: Vec<DVec3>,
}

const SOLID_N: usize = 2048;

fn solid_tables() -> &'static SolidNoise {
    static T: OnceLock<SolidNoise> = OnceLock::new();
    T.get_or_init(|| {
        let mut r = 1i32;
        let mut grad = vec![DVec3::ZERO; 2 * SOLID_N + 2];
        let mut perm = vec![0usize; 2 * SOLID_N + 2];
        for g in grad.iter_mut().take(SOLID_N) {
            loop {
                let mut v = [0.0; 3];
                for c in &mut v {
                    r = lcg(r);
                    *c = (((r >> 16) & 0x7FFF) as i64 % 4096 - 2048) as f64 / 2048.0;
                }
                let v = DVec3::from(v);
                let l2 = v.length_squared();
                if (1e-5..=1.0).contains(&l2) {
                    *g = v / l2.sqrt();
                    break;
                }
            }
        }
        for (i, p) in perm.iter_mut().take(SOLID_N + 1).enumerate() {
            *p = i;
        }
        perm[SOLID_N] = 0;
        let mut i = SOLID_N;
        while i >= 2 {
            let k = perm[i];
            r = lcg(r);
            let j = ((r >> 16) & 0x7FFF) as usize % SOLID_N;
            perm[i] = perm[j];
            perm[j] = k;
            i -= 2;
        }
        for i in 0..SOLID_N + 2 {
            perm[SOLID_N + i] = perm[i];
            grad[SOLID_N + i] = grad[i];
        }
        SolidNoise { perm, grad }
    })
}

/// Generator 3: Perlin-style solid noise.
fn solid_noise(p: DVec3) -> f64 {
    let t = solid_tables();
    let setup = |c: f64| {
        let v = c + 10_000_000.023_157_213;
        let b0 = (v.floor() as i64 & (SOLID_N as i64 - 1)) as usize;
        let b1 = (b0 + 1) & (SOLID_N - 1);
        let r0 = v - v.floor();
        (b0, b1, r0, r0 - 1.0, r0 * r0 * (3.0 - 2.0 * r0))
    };
    let (bx0, bx1, rx0, rx1, sx) = setup(p.x);
    let (by0, by1, ry0, ry1, sy) = setup(p.y);
    let (bz0, bz1, rz0, rz1, sz) = setup(p.z);
    let i = t.perm[bx0];
    let j = t.perm[bx1];
    let b00 = t.perm[i + by0];
    let b10 = t.perm[j + by0];
    let b01 = t.perm[i + by1];
    let b11 = t.perm[j + by1];
    let dot = |b: usize, x: f64, y: f64, z: f64| t.grad[b].dot(DVec3::new(x, y, z));
    let lerp = |t: f64, a: f64, b: f64| a + t * (b - a);
    let u = dot(b00 + bz0, rx0, ry0, rz0);
    let v = dot(b10 + bz0, rx1, ry0, rz0);
    let a = lerp(sx, u, v);
    let u = dot(b01 + bz0, rx0, ry1, rz0);
    let v = dot(b11 + bz0, rx1, ry1, rz0);
    let b = lerp(sx, u, v);
    let c = lerp(sy, a, b);
    let u = dot(b00 + bz1, rx0, ry0, rz1);
    let v = dot(b10 + bz1, rx1, ry0, rz1);
    let a = lerp(sx, u, v);
    let u = dot(b01 + bz1, rx0, ry1, rz1);
    let v = dot(b11 + bz1, rx1, ry1, rz1);
    let b = lerp(sx, u, v);
    let d = lerp(sy, a, b);
    (0.5 * (1.59 * lerp(sz, c, d) + 0.985)).clamp(0.0, 1.0)
}

/// POV-Ray's table of 32768 uniform random numbers in [0, 1): MT19937
/// (default seed 5489) outputs divided by 2^32.
pub fn random_table() -> &'static [f64] {
    static T: OnceLock<Vec<f64>> = OnceLock::new();
    T.get_or_init(|| {
        let mut mt = Mt19937::new(5489);
        (0..32768).map(|_| mt.next() as f64 / 4_294_967_296.0).collect()
    })
}

/// The standard 32-bit Mersenne Twister.
struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    fn new(seed: u32) -> Self {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            state[i] = 1_812_433_253u32
                .wrapping_mul(state[i - 1] ^ (state[i - 1] >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn next(&mut self) -> u32 {
        if self.index >= 624 {
            for i in 0..624 {
                let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
                let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
                if y & 1 != 0 {
                    v ^= 0x9908_b0df;
                }
                self.state[i] = v;
            }
            self.index = 0;
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_table_matches_povray() {
        let h = hash_table();
        let expected = [
            2291, 2574, 3654, 1557, 1196, 3388, 2637, 1820, 2436, 762, 2037, 3527, 1391, 3291, 581, 669,
        ];
        assert_eq!(&h[..16], &expected);
        assert_eq!(h[4096], h[0]);
    }

    #[test]
    fn noise_matches_povray() {
        // f_noise3d(0.3, 0.4, 0.5) with generator 2, from the rendering reference.
        let n = noise(DVec3::new(0.3, 0.4, 0.5), 2);
        assert!((n - 0.475871266933387).abs() < 1e-12, "{n}");
    }

    #[test]
    fn mersenne_twister_first_output() {
        let mut mt = Mt19937::new(5489);
        assert_eq!(mt.next(), 3_499_211_612);
    }
}
