//! The quaternion algebra of script 3.5.1, written out: q = c + u with a real part c and a
//! vector part u = x i + y j + z k, the Hamilton product (3.30) term by term, the conjugate
//! (3.39) and the norm (3.42); and the operator M(t, r)(p) = r p r* + t of 3.5.4 with its
//! concatenation law.
//!
//! ```
//! use stepwise_algorithms::transform::quaternion::algebra::Quaternion;
//!
//! let (i, j, k) = (Quaternion::I, Quaternion::J, Quaternion::K);
//! assert_eq!(i.mul(&j), k);
//! assert_eq!(j.mul(&i), k.neg());
//! // A quarter turn about z takes x to y.
//! let q = Quaternion::rotation([0.0, 0.0, 1.0], 90.0);
//! let p = q.rotate([1.0, 0.0, 0.0]);
//! assert!((p[0]).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12);
//! ```

use crate::color::num;
use crate::transform::matrix::{Matrix, clean};

pub use crate::transform::vector::{add, cross, dot, length, scale, text as vector_text};

/// A quaternion q = w + x i + y j + z k: the real part `w` (the script's c) and the vector part
/// u = (x, y, z).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Quaternion {
    /// The real part c.
    pub w: f64,
    /// The i component of u.
    pub x: f64,
    /// The j component of u.
    pub y: f64,
    /// The k component of u.
    pub z: f64,
}

impl Quaternion {
    /// 1 = 1 + 0i + 0j + 0k, the unit of the product (3.35).
    pub const ONE: Self = Self::new(1.0, 0.0, 0.0, 0.0);
    /// The basis element i.
    pub const I: Self = Self::new(0.0, 1.0, 0.0, 0.0);
    /// The basis element j.
    pub const J: Self = Self::new(0.0, 0.0, 1.0, 0.0);
    /// The basis element k.
    pub const K: Self = Self::new(0.0, 0.0, 0.0, 1.0);

    /// w + x i + y j + z k.
    pub const fn new(w: f64, x: f64, y: f64, z: f64) -> Self {
        Self { w, x, y, z }
    }

    /// c + u from its real part and its vector part.
    pub const fn from_parts(c: f64, u: [f64; 3]) -> Self {
        Self::new(c, u[0], u[1], u[2])
    }

    /// The pure quaternion 0 + v of a point v (3.49).
    pub const fn pure(v: [f64; 3]) -> Self {
        Self::from_parts(0.0, v)
    }

    /// cos(θ/2) + sin(θ/2) n (3.53): the rotation by `degrees` about the unit axis `n`,
    /// counter-clockwise looking from n's tip toward the origin.
    pub fn rotation(n: [f64; 3], degrees: f64) -> Self {
        let (sin, cos) = (degrees.to_radians() / 2.0).sin_cos();
        Self::from_parts(cos, scale(sin, n))
    }

    /// The real part c.
    pub const fn real(&self) -> f64 {
        self.w
    }

    /// The vector part u.
    pub const fn vector(&self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }

    /// `[w, x, y, z]`.
    pub const fn to_array(&self) -> [f64; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The Hamilton product `self · other` (3.30), formed from its terms.
    #[must_use]
    pub fn mul(&self, other: &Self) -> Self {
        HamiltonTerms::of(*self, *other).product()
    }

    /// q* = c - u (3.39).
    #[must_use]
    pub fn conjugate(&self) -> Self {
        Self::from_parts(self.w, scale(-1.0, self.vector()))
    }

    /// -q = -c - u (3.37); it describes the same rotation as q.
    #[must_use]
    pub fn neg(&self) -> Self {
        Self::new(-self.w, -self.x, -self.y, -self.z)
    }

    /// ‖q‖² = q q* = c² + x² + y² + z² (3.40 to 3.42).
    pub fn norm_squared(&self) -> f64 {
        self.w * self.w + dot(self.vector(), self.vector())
    }

    /// ‖q‖.
    pub fn norm(&self) -> f64 {
        self.norm_squared().sqrt()
    }

    /// The vector part of q p q* for p = 0 + v (3.52): v turned by q.
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        self.mul(&Self::pure(v)).mul(&self.conjugate()).vector()
    }

    /// The matrix R(q) with R(q) · v = q p q* for column vectors v, its entries formed from the
    /// components: (3.50) as a matrix, (c² - u·u) I + 2 u u^T + 2c [u]×.
    pub fn matrix(&self) -> Matrix<3> {
        let Self { w, x, y, z } = *self;
        let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
        Matrix([
            [
                ww + xx - yy - zz,
                2.0 * (x * y - w * z),
                2.0 * (x * z + w * y),
            ],
            [
                2.0 * (x * y + w * z),
                ww - xx + yy - zz,
                2.0 * (y * z - w * x),
            ],
            [
                2.0 * (x * z - w * y),
                2.0 * (y * z + w * x),
                ww - xx - yy + zz,
            ],
        ])
    }

    /// The rotation's angle Θ in degrees (0 to 360) and unit axis N, from q = cos(Θ/2) +
    /// sin(Θ/2) N; `None` for q = ±1, which turns about no particular axis.
    pub fn axis_angle(&self) -> Option<(f64, [f64; 3])> {
        let sin_half = length(self.vector());
        if sin_half < 1e-12 {
            return None;
        }
        let degrees = 2.0 * sin_half.atan2(self.w).to_degrees();
        Some((degrees, scale(1.0 / sin_half, self.vector())))
    }

    /// The quaternion as the script writes it, c + u: `0.7071 + (0, 0, 0.7071)`.
    pub fn text(&self) -> String {
        format!("{} + {}", num(clean(self.w)), vector_text(self.vector()))
    }
}

/// The terms of the Hamilton product q q' = (c c' - u · u') + (u × u' + c u' + c' u) (3.30),
/// with q = c + u on the left and q' = c' + u' on the right.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HamiltonTerms {
    /// The left factor q.
    pub left: Quaternion,
    /// The right factor q'.
    pub right: Quaternion,
    /// c c'.
    pub reals: f64,
    /// u · u'.
    pub dot: f64,
    /// u × u'.
    pub cross: [f64; 3],
    /// c u': the right vector scaled by the left real part.
    pub right_scaled: [f64; 3],
    /// c' u: the left vector scaled by the right real part.
    pub left_scaled: [f64; 3],
}

impl HamiltonTerms {
    /// Every term of `left · right`.
    pub fn of(left: Quaternion, right: Quaternion) -> Self {
        let (u, u2) = (left.vector(), right.vector());
        Self {
            left,
            right,
            reals: left.w * right.w,
            dot: dot(u, u2),
            cross: cross(u, u2),
            right_scaled: scale(left.w, u2),
            left_scaled: scale(right.w, u),
        }
    }

    /// The real part c c' - u · u'.
    pub fn real(&self) -> f64 {
        self.reals - self.dot
    }

    /// The vector part u × u' + c u' + c' u.
    pub fn vector(&self) -> [f64; 3] {
        add(add(self.cross, self.right_scaled), self.left_scaled)
    }

    /// The product.
    pub fn product(&self) -> Quaternion {
        Quaternion::from_parts(self.real(), self.vector())
    }
}

/// The operator M(t, r): p ↦ r p r* + t (3.56), which turns by the unit quaternion r first and
/// then moves by t; as a product of the pure operators M(t, r) = M(t, 1) · M(0, r) (the script's
/// (3.57) prints the factors the other way round).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Move {
    /// The translation t.
    pub t: [f64; 3],
    /// The rotation r.
    pub r: Quaternion,
}

impl Move {
    /// M(0, 1), which leaves every point where it is.
    pub const IDENTITY: Self = Self {
        t: [0.0; 3],
        r: Quaternion::ONE,
    };

    /// M(t, r)(p) = r p r* + t.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        add(self.r.rotate(p), self.t)
    }

    /// The concatenation `self · inner`, with `inner` applied first (3.59, corrected):
    /// M(t, r) · M(t', r') = M(t + r t' r*, r r'), since r (r' p r*' + t') r* + t =
    /// (r r') p (r r')* + (r t' r* + t). The script prints the rotation part as r r*, which is 1.
    #[must_use]
    pub fn then_inner(&self, inner: &Self) -> Self {
        Self {
            t: add(self.t, self.r.rotate(inner.t)),
            r: self.r.mul(&inner.r),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::Rng;
    use glam::{DQuat, DVec3};

    impl Rng {
        fn quaternion(&mut self) -> Quaternion {
            Quaternion::new(
                self.real(-3.0, 3.0),
                self.real(-3.0, 3.0),
                self.real(-3.0, 3.0),
                self.real(-3.0, 3.0),
            )
        }
    }

    /// The product by its definition: expand both factors over the basis 1, i, j, k and multiply
    /// the basis elements by the table (3.28).
    fn by_basis_table(a: Quaternion, b: Quaternion) -> [f64; 4] {
        // TABLE[m][n] = (sign, index) of e_m e_n, with e_0 = 1, e_1 = i, e_2 = j, e_3 = k:
        // i² = j² = k² = -1, ij = k, ji = -k, jk = i, kj = -i, ki = j, ik = -j.
        const TABLE: [[(f64, usize); 4]; 4] = [
            [(1.0, 0), (1.0, 1), (1.0, 2), (1.0, 3)],
            [(1.0, 1), (-1.0, 0), (1.0, 3), (-1.0, 2)],
            [(1.0, 2), (-1.0, 3), (-1.0, 0), (1.0, 1)],
            [(1.0, 3), (1.0, 2), (-1.0, 1), (-1.0, 0)],
        ];
        let (a, b) = (a.to_array(), b.to_array());
        let mut out = [0.0; 4];
        for (m, am) in a.iter().enumerate() {
            for (n, bn) in b.iter().enumerate() {
                let (sign, index) = TABLE[m][n];
                out[index] += sign * am * bn;
            }
        }
        out
    }

    fn glam(q: Quaternion) -> DQuat {
        DQuat::from_xyzw(q.x, q.y, q.z, q.w)
    }

    fn close(a: [f64; 4], b: [f64; 4], tolerance: f64) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance)
    }

    #[test]
    fn the_basis_table_holds() {
        let (one, i, j, k) = (Quaternion::ONE, Quaternion::I, Quaternion::J, Quaternion::K);
        assert_eq!(i.mul(&i), one.neg());
        assert_eq!(j.mul(&j), one.neg());
        assert_eq!(k.mul(&k), one.neg());
        assert_eq!(i.mul(&j), k);
        assert_eq!(j.mul(&i), k.neg());
        assert_eq!(j.mul(&k), i);
        assert_eq!(k.mul(&j), i.neg());
        assert_eq!(k.mul(&i), j);
        assert_eq!(i.mul(&k), j.neg());
        for q in [one, i, j, k] {
            assert_eq!(one.mul(&q), q);
            assert_eq!(q.mul(&one), q);
        }
    }

    #[test]
    fn the_product_agrees_with_the_basis_table_and_with_glam() {
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let mut differ = 0;
        for _ in 0..500 {
            let (a, b) = (rng.quaternion(), rng.quaternion());
            let product = a.mul(&b).to_array();
            assert!(close(product, by_basis_table(a, b), 1e-12), "{a:?} {b:?}");
            let by_glam = glam(a) * glam(b);
            assert!(close(
                product,
                [by_glam.w, by_glam.x, by_glam.y, by_glam.z],
                1e-12
            ));
            // The norm is multiplicative, and q q* = ‖q‖².
            assert!((a.mul(&b).norm() - a.norm() * b.norm()).abs() < 1e-9);
            let q_qbar = a.mul(&a.conjugate()).to_array();
            assert!(close(q_qbar, [a.norm_squared(), 0.0, 0.0, 0.0], 1e-12));
            differ += usize::from(!close(product, b.mul(&a).to_array(), 1e-9));
        }
        // Multiplication is not commutative.
        assert!(differ > 490);
    }

    #[test]
    fn rotations_agree_with_glam_and_rodrigues() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for _ in 0..500 {
            let axis = [
                rng.real(-2.0, 2.0),
                rng.real(-2.0, 2.0),
                rng.real(-2.0, 2.0),
            ];
            let n = scale(1.0 / length(axis), axis);
            let degrees = rng.real(-720.0, 720.0);
            let v = [
                rng.real(-5.0, 5.0),
                rng.real(-5.0, 5.0),
                rng.real(-5.0, 5.0),
            ];
            let q = Quaternion::rotation(n, degrees);
            let reference = DQuat::from_axis_angle(DVec3::from_array(n), degrees.to_radians());
            let q_array = q.to_array();
            assert!(close(
                q_array,
                [reference.w, reference.x, reference.y, reference.z],
                1e-12
            ));
            // Rodrigues: v cos θ + (n × v) sin θ + n (n · v)(1 - cos θ).
            let (sin, cos) = degrees.to_radians().sin_cos();
            let (n3, v3) = (DVec3::from_array(n), DVec3::from_array(v));
            let rodrigues = v3 * cos + n3.cross(v3) * sin + n3 * n3.dot(v3) * (1.0 - cos);
            let turned = q.rotate(v);
            assert!((DVec3::from_array(turned) - rodrigues).length() < 1e-9);
            assert!((DVec3::from_array(q.neg().rotate(v)) - rodrigues).length() < 1e-9);
            let by_matrix = q.matrix().apply(v);
            assert!((DVec3::from_array(by_matrix) - rodrigues).length() < 1e-9);
            let glam_matrix = Matrix::from(glam::DMat3::from_quat(reference));
            assert!(q.matrix().approx_eq(&glam_matrix, 1e-12));
            if let Some((angle, axis)) = q.axis_angle() {
                let back = Quaternion::rotation(axis, angle);
                assert!(close(back.to_array(), q_array, 1e-9));
            }
        }
    }

    #[test]
    fn the_terms_add_up_to_the_product() {
        let a = Quaternion::new(1.0, 2.0, 3.0, 4.0);
        let b = Quaternion::new(5.0, 6.0, 7.0, 8.0);
        let terms = HamiltonTerms::of(a, b);
        let exact =
            |got: &[f64], want: &[f64]| got.iter().zip(want).all(|(x, y)| (x - y).abs() < 1e-12);
        assert!(exact(&[terms.reals, terms.dot], &[5.0, 12.0 + 21.0 + 32.0]));
        // (2, 3, 4) × (6, 7, 8) = (3·8 - 4·7, 4·6 - 2·8, 2·7 - 3·6).
        assert!(exact(&terms.cross, &[-4.0, 8.0, -4.0]));
        assert!(exact(&terms.right_scaled, &[6.0, 7.0, 8.0]));
        assert!(exact(&terms.left_scaled, &[10.0, 15.0, 20.0]));
        assert!(exact(
            &terms.product().to_array(),
            &[-60.0, 12.0, 30.0, 24.0]
        ));
    }

    #[test]
    fn the_script_checks() {
        // q = cos 45° + sin 45° k turns (1, 0, 0) to (0, 1, 0), and r r* = 1 for a unit r.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let q = Quaternion::new(h, 0.0, 0.0, h);
        let turned = q.rotate([1.0, 0.0, 0.0]);
        assert!((DVec3::from_array(turned) - DVec3::Y).length() < 1e-15);
        let r = Quaternion::rotation(scale(1.0 / 3.0, [1.0, 2.0, 2.0]), 77.0);
        assert!(close(
            r.mul(&r.conjugate()).to_array(),
            [1.0, 0.0, 0.0, 0.0],
            1e-15
        ));
        // The script's (3.59) with r r* as the rotation part would forget both rotations.
        let m = Move {
            t: [1.0, 0.0, 0.0],
            r,
        };
        let inner = Move {
            t: [0.0, 2.0, 0.0],
            r: Quaternion::rotation([0.0, 0.0, 1.0], 30.0),
        };
        let chained = m.then_inner(&inner);
        assert!(!close(chained.r.to_array(), [1.0, 0.0, 0.0, 0.0], 1e-3));
        for p in [[1.0, 2.0, 3.0], [-4.0, 0.5, 2.0]] {
            let direct = m.apply(inner.apply(p));
            assert!(
                (DVec3::from_array(chained.apply(p)) - DVec3::from_array(direct)).length() < 1e-12
            );
        }
        // (3.57) corrected: M(t, r) = M(t, 1) · M(0, r); the printed order is a different map.
        let translate = Move {
            t: m.t,
            r: Quaternion::ONE,
        };
        let turn = Move { t: [0.0; 3], r };
        let corrected = translate.then_inner(&turn);
        let printed = turn.then_inner(&translate);
        for p in [[1.0, 2.0, 3.0], [-4.0, 0.5, 2.0]] {
            let want = DVec3::from_array(m.apply(p));
            assert!((DVec3::from_array(corrected.apply(p)) - want).length() < 1e-12);
            assert!((DVec3::from_array(printed.apply(p)) - want).length() > 1e-3);
        }
    }

    #[test]
    fn the_matrix_is_the_script_3_48_transposed() {
        // (3.48) for row vectors: P' = P · R with R = cos Θ I + (1 - cos Θ) N^T N + sin Θ A_N.
        let n = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
        let theta = 60.0_f64;
        let (s, c) = theta.to_radians().sin_cos();
        let a_n = [[0.0, n[2], -n[1]], [-n[2], 0.0, n[0]], [n[1], -n[0], 0.0]];
        let mut r348 = [[0.0; 3]; 3];
        for (i, row) in r348.iter_mut().enumerate() {
            for (j, entry) in row.iter_mut().enumerate() {
                let identity = if i == j { 1.0 } else { 0.0 };
                *entry = c * identity + (1.0 - c) * n[i] * n[j] + s * a_n[i][j];
            }
        }
        let transposed = Matrix([0, 1, 2].map(|i| [0, 1, 2].map(|j| r348[j][i])));
        let q = Quaternion::rotation(n, theta);
        assert!(q.matrix().approx_eq(&transposed, 1e-12));
        assert!(!q.matrix().approx_eq(&Matrix(r348), 1e-3));
    }
}
