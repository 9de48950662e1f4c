//! The availability table and the optimum search (SOAP.md §8.4, §8.5), together with SOAP II's
//! (mutable) timing table, because SOAP's block walk runs past the end of the availability table
//! into the timing words of ops 00–15 when given addresses ≥ 2000.

use crate::optable::timing_word;

/// Number of ten-digit availability words.
pub const AVAIL_WORDS: usize = 200;

/// The drum word of availability word `k`, digit `b` (b = 0 is the leftmost digit).
pub fn address_of(k: usize, b: usize) -> i64 {
    (500 * (k % 4) + 50 * b + k / 4) as i64
}

/// The (word, digit) of an address, by SOAP's formula — also for addresses ≥ 2000, where it
/// points at the wrong drum word or into the timing table.
pub fn slot_of(a: i64) -> (usize, usize) {
    let a = a.rem_euclid(10000) as usize;
    (4 * (a % 50) + a / 500, (a % 500) / 50)
}

/// Availability digits plus the timing words SOAP II consults.
#[derive(Debug, Clone)]
pub struct Tables {
    /// Availability words 0–199, ten digits each (non-zero = free).
    avail: [[u8; 10]; AVAIL_WORDS],
    /// The timing words of ops 00–99 (words 200–215 of the walk are ops 00–15).
    timing: [u64; 100],
}

impl Default for Tables {
    fn default() -> Self {
        let mut timing = [0u64; 100];
        for (op, t) in timing.iter_mut().enumerate() {
            *t = timing_word(op as u8);
        }
        Tables {
            avail: [[1; 10]; AVAIL_WORDS],
            timing,
        }
    }
}

impl Tables {
    /// Marks every drum word free (the timing table is not restored).
    pub fn free_all(&mut self) {
        self.avail = [[1; 10]; AVAIL_WORDS];
    }

    /// The current timing word of an op.
    pub fn timing(&self, op: u8) -> u64 {
        self.timing[op as usize % 100]
    }

    /// True if drum word `a` (0–1999) is free.
    pub fn is_free(&self, a: i64) -> bool {
        let (k, b) = slot_of(a);
        k < AVAIL_WORDS && self.avail[k][b] != 0
    }

    /// Availability word `k` as ten digits.
    pub fn word(&self, k: usize) -> u64 {
        self.avail[k]
            .iter()
            .fold(0u64, |w, &d| w * 10 + u64::from(d))
    }

    /// Replaces availability word `k` (a load card, §11).
    pub fn set_word(&mut self, k: usize, w: u64) {
        if k >= AVAIL_WORDS {
            return;
        }
        for b in 0..10 {
            self.avail[k][b] = ((w / 10u64.pow(9 - b as u32)) % 10) as u8;
        }
    }

    /// Sets digit `b` of walk word `k` (availability word, or timing word of op k − 200).
    fn set_slot(&mut self, k: usize, b: usize, value: u8) {
        if k < AVAIL_WORDS {
            self.avail[k][b] = value;
        } else if k - AVAIL_WORDS < 100 {
            let t = &mut self.timing[k - AVAIL_WORDS];
            let p = 10u64.pow(9 - b as u32);
            let old = (*t / p) % 10;
            *t = *t - old * p + u64::from(value) * p;
        }
    }

    /// The slots (word, digit) the walk of §8.4 visits for n + 1 consecutive words from `a`.
    pub fn walk_slots(a: i64, n: i64) -> impl Iterator<Item = (usize, usize)> {
        let (mut k, mut b) = slot_of(a);
        (0..=n).map(move |i| {
            let here = (k, b);
            if i < n {
                if k < 196 {
                    k += 4;
                } else if b < 9 {
                    k -= 196;
                    b += 1;
                } else {
                    k -= 195;
                    b = 0;
                }
            }
            here
        })
    }

    /// The drum words (0–1999) a walk touches.
    pub fn walk_addresses(a: i64, n: i64) -> Vec<i64> {
        Self::walk_slots(a, n)
            .filter(|&(k, _)| k < AVAIL_WORDS)
            .map(|(k, b)| address_of(k, b))
            .collect()
    }

    /// The walk of §8.4: sets n + 1 consecutive slots from address `a` to `value`
    /// (0 = reserve, 1 = free).
    pub fn walk(&mut self, a: i64, n: i64, value: u8) {
        for (k, b) in Self::walk_slots(a, n) {
            self.set_slot(k, b, value);
        }
    }

    /// Reserves a single word (SYN, type-2 locations).
    pub fn reserve(&mut self, a: i64) {
        self.walk(a, 0, 0);
    }

    /// The search of §8.5 from position `p`: reserves and returns the first free word, or `None`
    /// when the drum is packed.
    pub fn find_and_reserve(&mut self, p: i64) -> Option<i64> {
        let start = 4 * p.rem_euclid(50) as usize;
        for j in 0..AVAIL_WORDS {
            let k = (start + j) % AVAIL_WORDS;
            if let Some(b) = self.avail[k].iter().position(|&d| d != 0) {
                self.avail[k][b] = 0;
                return Some(address_of(k, b));
            }
        }
        None
    }

    /// Number of free drum words.
    #[cfg(test)]
    pub fn free_count(&self) -> usize {
        self.avail.iter().flatten().filter(|&&d| d != 0).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_round_trip() {
        for a in 0..2000 {
            let (k, b) = slot_of(a);
            assert_eq!(address_of(k, b), a);
        }
    }

    #[test]
    fn search_order() {
        let mut t = Tables::default();
        assert_eq!(t.find_and_reserve(4), Some(4));
        assert_eq!(t.find_and_reserve(4), Some(54));
        t.walk(5, 0, 0);
        t.walk(55, 1950 / 50 - 1, 0);
        // position 5 now has only 0505.. etc; reserve all of position 5
        for a in (5..2000).step_by(50) {
            t.reserve(a);
        }
        assert_eq!(t.find_and_reserve(5), Some(6));
    }

    #[test]
    fn walk_wraps_to_0001() {
        let mut t = Tables::default();
        t.walk(1999, 1, 0);
        assert!(!t.is_free(1999));
        assert!(!t.is_free(1));
        assert!(t.is_free(0));
    }

    #[test]
    fn walk_outside_drum_hits_wrong_words() {
        let mut t = Tables::default();
        t.reserve(9000);
        assert!(!t.is_free(1004));
        t.reserve(8002);
        assert!(!t.is_free(6));
        t.reserve(9046);
        assert_eq!(t.timing(2), 3_2322_0999);
        t.reserve(9999);
        assert_eq!(t.timing(15), 33_0504_0990);
    }

    #[test]
    fn packed_drum() {
        let mut t = Tables::default();
        t.walk(0, 1999, 0);
        assert_eq!(t.free_count(), 0);
        assert_eq!(t.find_and_reserve(0), None);
    }
}
