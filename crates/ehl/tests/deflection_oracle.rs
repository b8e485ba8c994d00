//! FFT deflection against the O(N²) oracle (`elastic::direct`, the literal sum of paper
//! Eq. 28) on random and on Hertzian pressures, N = 65 … 4097 (the unit tests in
//! `elastic/fft.rs` cover small N). Tolerance: max |D_fft − D_direct| ≤ 1e-12 · max |D|
//! (the FFT's rounding grows like ε log N; measured ≤ 2.5e-14 here).

use ehl::elastic::Deflection;
use ehl::elastic::direct::DirectDeflection;
use ehl::elastic::fft::FftDeflection;

/// A small fixed-seed generator (xorshift64*), so the test needs no dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn compare(p: &[f64], dx: f64) -> f64 {
    let n = p.len();
    let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
    FftDeflection::new(n).apply(p, dx, &mut a);
    DirectDeflection::new(n).apply(p, dx, &mut b);
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let err = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    err / scale
}

#[test]
fn fft_matches_direct_on_random_pressures() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for n in [65, 257, 1000, 1025, 4097] {
        let p: Vec<f64> = (0..n).map(|_| rng.next()).collect();
        let dx = 6.0 / (n - 1) as f64;
        let e = compare(&p, dx);
        eprintln!("random N = {n}: relative error {e:.2e}");
        assert!(e < 1e-12, "N = {n}: {e:.3e}");
    }
}

#[test]
fn fft_matches_direct_on_hertzian_pressures() {
    for n in [129, 513, 2049, 4097] {
        let (xa, xb) = (-4.5, 1.5);
        let dx = (xb - xa) / (n - 1) as f64;
        let p: Vec<f64> = (0..n)
            .map(|i| {
                let x = xa + i as f64 * dx;
                (1.0 - x * x).max(0.0).sqrt()
            })
            .collect();
        let e = compare(&p, dx);
        eprintln!("Hertz N = {n}: relative error {e:.2e}");
        assert!(e < 1e-12, "N = {n}: {e:.3e}");
    }
}
