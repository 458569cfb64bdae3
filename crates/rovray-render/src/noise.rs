//! POV-Ray's noise lattice: the hash (permutation) table, built by the same
//! algorithm from the same seed as POV-Ray's, so jitter and (later) noise
//! patterns reproduce its values.

use std::sync::OnceLock;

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
}
