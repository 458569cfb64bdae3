//! A cheap hasher for keys that are already small unique numbers (interned
//! identifiers, token positions, addresses): one multiplication spreads
//! them well enough, where the standard SipHash costs tens of
//! instructions a look-up on the evaluator's and the scene set-up's most
//! frequent operations.

/// Multiplicative hashing of integer keys (bytes fall back to an FNV step).
#[derive(Default, Clone, Copy)]
pub struct CheapHasher(u64);

impl std::hash::Hasher for CheapHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn write_u32(&mut self, n: u32) {
        self.0 = (self.0 ^ n as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }

    fn write_u64(&mut self, n: u64) {
        self.0 = (self.0 ^ n).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        self.0 ^= self.0 >> 29;
    }

    fn write_usize(&mut self, n: usize) {
        self.write_u64(n as u64);
    }
}

/// A `HashMap` with [`CheapHasher`].
pub type CheapMap<K, V> = std::collections::HashMap<K, V, std::hash::BuildHasherDefault<CheapHasher>>;
