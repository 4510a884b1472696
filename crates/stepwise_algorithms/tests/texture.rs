//! Texture mapping (8.5) against the script's worked examples where they are right, and against
//! references written here everywhere: the inverse functions as closed forms, the camera from
//! glam's rotations, the footprint's average by brute-force sampling, and the bump normal against
//! the normal of the displaced surface itself.

#![allow(
    clippy::many_single_char_names,
    reason = "the references use the script's names: u, v, x, y, z, A, B, C, D"
)]
#![allow(
    clippy::float_cmp,
    reason = "pixel corners are whole numbers and a bilinear sample is compared with itself"
)]
#![allow(
    clippy::needless_range_loop,
    reason = "the printed tables are indexed by column, as printed"
)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

use glam::{DMat3, DVec3};
use serde_json::{Value, json};
use stepwise_algorithms::find;
use stepwise_algorithms::texture::bump::{Samples, finite_differences, perturbed_normal};
use stepwise_algorithms::texture::inverse::{InverseInput, corners, filter};
use stepwise_algorithms::texture::mapping::{MappingInput, cylinder_uv, octant_point};
use stepwise_algorithms::texture::{Texture, pi_fraction};

/// A xorshift generator: the tests' random inputs, the same on every run.
struct Rng(u64);

impl Rng {
    fn bits(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn real(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.bits() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn vector(&mut self) -> DVec3 {
        DVec3::new(
            self.real(-2.0, 2.0),
            self.real(-2.0, 2.0),
            self.real(-2.0, 2.0),
        )
    }
}

fn output(id: &str, input: &Value) -> Value {
    let algorithm = find(id).expect("registered");
    let mut run = algorithm.start(input).expect("a valid input");
    run.seek(run.total_steps());
    run.output()
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

#[test]
fn table_8_1_is_reproduced_with_theta_pi_over_8() {
    // The script's x, y, z to two decimals, for u = 1/4 and v = 0, 1/4, 1/2, 3/4, 1.
    let printed = [
        [0.38, 0.0, 0.92],
        [0.38, 0.20, 0.91],
        [0.35, 0.38, 0.85],
        [0.32, 0.56, 0.77],
        [0.27, 0.71, 0.65],
    ];
    let uv: Vec<[f64; 2]> = (0..=4).map(|k| [0.25, f64::from(k) / 4.0]).collect();
    let out = output(
        "texture.mapping",
        &json!({"surface": "octant", "uv": uv.clone()}),
    );
    let points = out["points"].as_array().expect("points");
    assert_eq!(points.len(), 5);
    for (k, (point, xyz)) in points.iter().zip(printed).enumerate() {
        // θ = (π/2) u = π/8 for every row: the script's θ column prints π/2.
        assert!(close(
            point["theta"].as_f64().expect("a number"),
            PI / 8.0,
            1e-12
        ));
        let phi = FRAC_PI_2 - FRAC_PI_4 * f64::from(k as u8) / 4.0;
        assert!(close(point["phi"].as_f64().expect("a number"), phi, 1e-12));
        for (axis, printed) in ["x", "y", "z"].into_iter().zip(xyz) {
            let value = point[axis].as_f64().expect("a number");
            assert!(
                close(value, printed, 0.005 + 1e-9),
                "row {k} {axis}: {value} vs {printed}"
            );
        }
    }
    // The constants of the script: A = π/2, B = 0, C = -π/4, D = π/2.
    let [a, b, c, d] = MappingInput::octant(uv).constants();
    assert_eq!(
        [a, b, c, d].map(pi_fraction),
        [
            Some("π/2".into()),
            Some("0".into()),
            Some("-π/4".into()),
            Some("π/2".into())
        ]
    );
}

#[test]
fn the_octant_s_points_lie_on_the_sphere_and_invert_back_to_their_texture_point() {
    let mut rng = Rng(0x5eed_1234);
    for _ in 0..500 {
        let mut input = MappingInput::octant(Vec::new());
        input.theta_at = [rng.real(0.0, 180.0), rng.real(180.0, 360.0)];
        input.phi_at = [rng.real(90.0, 180.0), rng.real(0.0, 89.0)];
        let (u, v) = (rng.real(0.0, 1.0), rng.real(0.0, 1.0));
        let p = octant_point(&input, [u, v]);
        assert!(close(p.x * p.x + p.y * p.y + p.z * p.z, 1.0, 1e-12));
        // The inverse functions (8.30), written from the control points directly.
        let [t0, t1] = input.theta_at.map(f64::to_radians);
        let [p0, p1] = input.phi_at.map(f64::to_radians);
        let phi = p.y.acos();
        let theta = p.x.atan2(p.z).rem_euclid(TAU);
        assert!(close(phi, p.phi, 1e-9));
        assert!(close(theta, p.theta.rem_euclid(TAU), 1e-9) || phi.sin() < 1e-6);
        // u from the recovered θ (mod 2π, back into the patch's range).
        let recovered = t0 + (theta - t0).rem_euclid(TAU);
        let recovered = if recovered > t0.max(t1) + 1e-9 {
            recovered - TAU
        } else {
            recovered
        };
        if phi.sin() > 1e-6 {
            assert!(
                close((recovered - t0) / (t1 - t0), u, 1e-9),
                "{recovered} {t0} {t1} {u}"
            );
        }
        assert!(close((phi - p0) / (p1 - p0), v, 1e-9));
    }
}

#[test]
fn the_cylinder_gives_back_the_texture_point_its_wall_point_came_from() {
    let mut rng = Rng(0x00c0_ffee);
    for _ in 0..1000 {
        let (r, h) = (rng.real(0.1, 10.0), rng.real(0.1, 10.0));
        let (u, v) = (rng.real(0.0, 1.0), rng.real(0.0, 1.0));
        let angle = TAU * u;
        let point = [r * angle.cos(), r * angle.sin(), v * h];
        let ([got_u, got_v], u_prime) = cylinder_uv(r, h, point);
        assert!(close(got_v, v, 1e-12));
        assert!(close(got_u, u, 1e-9), "u {u}: {got_u}");
        assert!((0.0..=0.5).contains(&u_prime));
    }
    let out = output(
        "texture.mapping",
        &json!({"surface": "cylinder", "radius": 2, "height": 4,
                "points": [[2, 0, 0], [0, 2, 1], [-2, 0, 2], [0, -2, 4]]}),
    );
    assert_eq!(
        out["uv"],
        json!([[0.0, 0.0], [0.25, 0.25], [0.5, 0.5], [0.75, 1.0]])
    );
}

/// The script's corner tables of 8.5.3: x', y', z'; x, y, z; φ, θ in degrees; u, v.
const SCRIPT_CORNERS: [[f64; 12]; 4] = [
    [
        0.3125, -0.0625, 0.948, 0.795, 0.493, 0.341, 60.50, 66.04, 0.734, 0.656, 21.0, 15.0,
    ],
    [
        0.3750, -0.0625, 0.925, 0.826, 0.479, 0.296, 61.34, 70.30, 0.781, 0.636, 22.0, 15.0,
    ],
    [
        0.3750, 0.0, 0.927, 0.802, 0.532, 0.272, 57.88, 71.28, 0.792, 0.714, 22.0, 16.0,
    ],
    [
        0.3125, 0.0, 0.950, 0.771, 0.545, 0.329, 56.99, 66.88, 0.743, 0.734, 21.0, 16.0,
    ],
];

#[test]
fn the_script_s_pixel_corners_are_reproduced_but_for_one_world_z() {
    let corners = corners(&InverseInput::script()).expect("the script's pixel");
    for (k, (corner, printed)) in corners.iter().zip(SCRIPT_CORNERS).enumerate() {
        assert_eq!(corner.pixel, [printed[10], printed[11]]);
        for c in 0..3 {
            assert!(
                close(corner.camera[c], printed[c], 0.0005 + 1e-9),
                "{k} camera {c}"
            );
        }
        for c in 0..3 {
            let (got, want) = (corner.world[c], printed[3 + c]);
            if k == 0 && c == 2 {
                // Printed 0.341; [x' y' z'] · T⁻¹ gives 0.353 (docs/errata.md).
                assert!(close(got, 0.353, 0.0005), "{got}");
                assert!(!close(got, want, 0.005));
            } else {
                assert!(close(got, want, 0.0015), "{k} world {c}: {got} vs {want}");
            }
        }
        assert!(close(corner.phi.to_degrees(), printed[6], 0.03), "{k} φ");
        assert!(close(corner.theta.to_degrees(), printed[7], 0.03), "{k} θ");
        assert!(close(corner.u, printed[8], 0.0015), "{k} u");
        assert!(close(corner.v, printed[9], 0.0015), "{k} v");
    }
}

#[test]
fn every_corner_goes_back_to_its_pixel_through_glam_s_rotations() {
    let mut rng = Rng(0x00dd_ba11);
    let mut checked = 0;
    for _ in 0..1500 {
        let input = InverseInput {
            pixel: [rng.real(0.0, 31.0).floor(), rng.real(0.0, 31.0).floor()],
            resolution: 32,
            rotate_y: rng.real(-80.0, -10.0),
            rotate_x: rng.real(5.0, 60.0),
            texture: Texture::SCRIPT,
        };
        let Ok(corners) = corners(&input) else {
            continue;
        };
        // Turning -45° about y and then 35° about x, as column vectors: R_x · R_y.
        let camera_from_world = DMat3::from_rotation_x(input.rotate_x.to_radians())
            * DMat3::from_rotation_y(input.rotate_y.to_radians());
        for corner in corners {
            let world = DVec3::from(corner.world);
            let camera = camera_from_world * world;
            assert!((camera - DVec3::from(corner.camera)).length() < 1e-12);
            assert!(close(world.length(), 1.0, 1e-12));
            // The texture point maps back onto the same world point.
            let theta = FRAC_PI_2 * corner.u;
            let phi = FRAC_PI_2 - FRAC_PI_4 * corner.v;
            let again = DVec3::new(theta.sin() * phi.sin(), phi.cos(), theta.cos() * phi.sin());
            assert!((again - world).length() < 1e-9);
            // And onto the pixel corner: x' = P_x / 16 - 1.
            assert!(close((camera.x + 1.0) * 16.0, corner.pixel[0], 1e-9));
            assert!(close((camera.y + 1.0) * 16.0, corner.pixel[1], 1e-9));
            checked += 1;
        }
    }
    assert!(checked > 400, "only {checked} corners on the octant");
}

#[test]
fn the_footprint_s_average_matches_brute_force_sampling() {
    let texels = Texture::SCRIPT.texels();
    let mut rng = Rng(0xfee1_600d);
    for _ in 0..40 {
        // A random convex quadrilateral: a parallelogram with its corners nudged.
        let (cu, cv) = (rng.real(0.2, 0.8), rng.real(0.2, 0.8));
        let (a, b) = (
            [rng.real(0.02, 0.1), rng.real(-0.03, 0.03)],
            [rng.real(-0.03, 0.03), rng.real(0.02, 0.1)],
        );
        let quad = [
            [cu - a[0] - b[0], cv - a[1] - b[1]],
            [cu + a[0] - b[0], cv + a[1] - b[1]],
            [cu + a[0] + b[0], cv + a[1] + b[1]],
            [cu - a[0] + b[0], cv - a[1] + b[1]],
        ];
        let filtered = filter(&texels, &quad);
        assert!(!filtered.bilinear);
        // Brute force: the texel under each of many points inside the quadrilateral.
        let (mut sum, mut count) = (0.0, 0.0);
        let n = 400;
        for j in 0..n {
            for i in 0..n {
                let (s, t) = (
                    (f64::from(i) + 0.5) / f64::from(n),
                    (f64::from(j) + 0.5) / f64::from(n),
                );
                let (u, v) = (cu - 0.2 + 0.4 * s, cv - 0.2 + 0.4 * t);
                if inside(&quad, [u, v]) {
                    sum += texels.nearest(u, v)[0];
                    count += 1.0;
                }
            }
        }
        let brute = sum / count;
        assert!(
            close(filtered.value[0], brute, 0.02),
            "{} vs {brute}",
            filtered.value[0]
        );
    }
}

fn inside(quad: &[[f64; 2]; 4], p: [f64; 2]) -> bool {
    let sides: Vec<f64> = (0..4)
        .map(|k| {
            let (a, b) = (quad[k], quad[(k + 1) % 4]);
            (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        })
        .collect();
    sides.iter().all(|s| *s >= 0.0) || sides.iter().all(|s| *s <= 0.0)
}

#[test]
fn a_footprint_under_one_texel_is_interpolated_bilinearly() {
    let texels = Texture::Checker(4).texels();
    let d = 0.2 / 32.0;
    let (u, v) = (0.3, 0.6);
    let quad = [
        [u - d, v - d],
        [u + d, v - d],
        [u + d, v + d],
        [u - d, v + d],
    ];
    let filtered = filter(&texels, &quad);
    assert!(filtered.bilinear);
    assert_eq!(filtered.value, texels.bilinear(u, v));
}

#[test]
fn on_a_plane_the_perturbed_normal_is_the_displaced_plane_s_normal() {
    let mut rng = Rng(0xb0b_5eed);
    for _ in 0..500 {
        let (ps, pt) = (rng.vector(), rng.vector());
        let n = ps.cross(pt);
        if n.length() < 0.1 {
            continue;
        }
        let (bu, bv) = (rng.real(-3.0, 3.0), rng.real(-3.0, 3.0));
        // P'(s, t) = s P_s + t P_t + (B_u s + B_v t) N / |N|: its tangents and their cross product.
        let unit = n / n.length();
        let exact = (ps + bu * unit).cross(pt + bv * unit);
        let got = DVec3::from(perturbed_normal(ps.into(), pt.into(), bu, bv));
        assert!(
            (got - exact).length() < 1e-9 * exact.length().max(1.0),
            "{got} vs {exact}"
        );
        // The script's (8.34), N + B_u (N x P_t) + B_v (N x P_s), misses it whenever B_v ≠ 0.
        let script = n + bu * n.cross(pt) + bv * n.cross(ps);
        if bv.abs() > 0.1 && n.length() > 0.5 {
            assert!((script.normalize() - exact.normalize()).length() > 1e-3);
        }
    }
}

#[test]
fn on_a_sphere_the_first_order_normal_approaches_the_displaced_one() {
    // A bump B = ε sin(3θ) cos(2φ) on the script's unit sphere, parametrized by (a, b) = (φ, θ)
    // so that N = P_a x P_b points outwards.
    let surface = |s: f64, t: f64| DVec3::new(s.sin() * t.sin(), t.cos(), s.cos() * t.sin());
    let (s, t) = (0.7, 1.1);
    let h = 1e-5;
    let mut errors = Vec::new();
    for epsilon in [0.02, 0.002] {
        let bump = |s: f64, t: f64| epsilon * (3.0 * s).sin() * (2.0 * t).cos();
        // Parameters (a, b) = (t, s) so that P_a x P_b points outwards.
        let p = |a: f64, b: f64| surface(b, a);
        let n_at = |a: f64, b: f64| {
            let pa = (p(a + h, b) - p(a - h, b)) / (2.0 * h);
            let pb = (p(a, b + h) - p(a, b - h)) / (2.0 * h);
            pa.cross(pb)
        };
        let displaced = |a: f64, b: f64| p(a, b) + bump(b, a) * n_at(a, b).normalize();
        let da = (displaced(t + h, s) - displaced(t - h, s)) / (2.0 * h);
        let db = (displaced(t, s + h) - displaced(t, s - h)) / (2.0 * h);
        let exact = da.cross(db);
        let pa = (p(t + h, s) - p(t - h, s)) / (2.0 * h);
        let pb = (p(t, s + h) - p(t, s - h)) / (2.0 * h);
        let ba = (bump(s, t + h) - bump(s, t - h)) / (2.0 * h);
        let bb = (bump(s + h, t) - bump(s - h, t)) / (2.0 * h);
        let got = DVec3::from(perturbed_normal(pa.into(), pb.into(), ba, bb));
        errors.push(got.normalize().angle_between(exact.normalize()));
    }
    // The neglected B N_s terms shrink with the bump and, on a sphere, lie mostly along N: ten
    // times lower, about a hundred times closer (without the 1/|N| the error only falls tenfold).
    assert!(errors[1] < errors[0] / 50.0, "{errors:?}");
    assert!(errors[1] < 1e-4, "{errors:?}");
}

#[test]
fn finite_differences_give_a_bilinear_bump_s_slopes_at_the_centre() {
    let mut rng = Rng(0x1dea_5eed);
    for _ in 0..200 {
        let [a, b, c, d] = [0; 4].map(|_| rng.real(-2.0, 2.0));
        let bump = |u: f64, v: f64| a + b * u + c * v + d * u * v;
        let (u1, v1, du, dv) = (
            rng.real(0.0, 1.0),
            rng.real(0.0, 1.0),
            rng.real(0.01, 0.2),
            rng.real(0.01, 0.2),
        );
        let (u2, v2) = (u1 + du, v1 + dv);
        let [bu, bv] = finite_differences(&Samples {
            b: [bump(u1, v1), bump(u2, v1), bump(u1, v2), bump(u2, v2)],
            du,
            dv,
        });
        // ∂B/∂u = b + d v and ∂B/∂v = c + d u, at the centre of the four samples.
        assert!(close(bu, b + d * (v1 + v2) / 2.0, 1e-9));
        assert!(close(bv, c + d * (u1 + u2) / 2.0, 1e-9));
    }
}

#[test]
fn the_cli_outputs_follow_the_contract() {
    let out = output(
        "texture.inverse_mapping",
        &json!({"pixel": [21, 15], "resolution": 32, "rotate_y": -45, "rotate_x": 35}),
    );
    let corners = out["corners"].as_array().expect("corners");
    let pixels: Vec<Value> = corners.iter().map(|c| c["pixel"].clone()).collect();
    assert_eq!(
        pixels,
        [
            json!([21.0, 15.0]),
            json!([22.0, 15.0]),
            json!([22.0, 16.0]),
            json!([21.0, 16.0])
        ]
    );
    for corner in corners {
        for field in ["camera", "world"] {
            assert_eq!(corner[field].as_array().map(Vec::len), Some(3));
        }
        for field in ["phi", "theta", "u", "v"] {
            assert!(corner[field].is_f64(), "{field}");
        }
    }
    let out = output(
        "texture.bump",
        &json!({"ps": [1, 0, 0], "pt": [0, 1, 0], "bu": 0.5, "bv": 0.25}),
    );
    assert_eq!(out["normal"], json!([-0.5, -0.25, 1.0]));
}

#[test]
fn every_mip_level_is_the_mean_of_its_block_of_texels() {
    use stepwise_algorithms::texture::filtering::Pyramid;
    for texture in [Texture::Checker(4), Texture::Bricks(2), Texture::SCRIPT] {
        let base = texture.texels();
        let pyramid = Pyramid::new(&base);
        assert_eq!(
            pyramid.levels.last().map(|l| (l.width, l.height)),
            Some((1, 1))
        );
        for (k, level) in pyramid.levels.iter().enumerate() {
            let block = 1usize << k;
            assert_eq!(level.width, base.width / block);
            for j in 0..level.height {
                for i in 0..level.width {
                    let mut sum = 0.0;
                    for y in j * block..(j + 1) * block {
                        for x in i * block..(i + 1) * block {
                            sum += f64::from(base.values[y * base.width + x][0]);
                        }
                    }
                    let mean = sum / (block * block) as f64;
                    let got = f64::from(level.values[j * level.width + i][0]);
                    assert!(
                        close(got, mean, 1e-5),
                        "level {k} ({i}, {j}): {got} vs {mean}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_summed_area_box_is_the_brute_force_mean_of_the_repeated_texture() {
    use stepwise_algorithms::texture::filtering::SummedArea;
    let base = Texture::Bricks(2).texels();
    let table = SummedArea::new(&base);
    let mut rng = Rng(0x5a7_7ab1e);
    let n = base.width as i64;
    for _ in 0..300 {
        // Boxes anywhere on the repeated texture, some spanning several periods.
        let x0 = (rng.real(-3.0, 3.0) * n as f64).floor() as i64;
        let y0 = (rng.real(-3.0, 3.0) * n as f64).floor() as i64;
        let (x1, y1) = (
            x0 + 1 + (rng.real(0.0, 2.5) * n as f64) as i64,
            y0 + 1 + (rng.real(0.0, 0.3) * n as f64) as i64,
        );
        let (_, mean) = table.box_mean([x0, y0, x1, y1]);
        let mut sum = 0.0;
        for y in y0..y1 {
            for x in x0..x1 {
                sum += base.at(x, y)[1];
            }
        }
        let brute = sum / ((x1 - x0) * (y1 - y0)) as f64;
        assert!(
            close(mean[1], brute, 1e-9),
            "{:?}: {} vs {brute}",
            [x0, y0, x1, y1],
            mean[1]
        );
    }
}

#[test]
fn interpolating_v_over_w_and_one_over_w_gives_the_ray_s_v_and_affine_does_not() {
    use stepwise_algorithms::texture::filtering::{FilterInput, Method, Scene3};
    let camera = Scene3::new(&FilterInput::example(Method::Nearest));
    let column: Vec<(f64, f64, f64)> = (0..48)
        .filter_map(|y| {
            let f = camera.footprint(20, y)?;
            Some((f64::from(y), f.texel[1], f.depth))
        })
        .collect();
    let (&(y0, v0, w0), &(y1, v1, w1)) =
        (column.first().expect("hits"), column.last().expect("hits"));
    let mut affine_error = 0.0_f64;
    for &(y, v, _) in &column {
        let t = (y - y0) / (y1 - y0);
        let correct = ((1.0 - t) * v0 / w0 + t * v1 / w1) / ((1.0 - t) / w0 + t / w1);
        assert!(
            close(correct, v, 1e-6 * v.abs().max(1.0)),
            "row {y}: {correct} vs {v}"
        );
        affine_error = affine_error.max((v0 + t * (v1 - v0) - v).abs());
    }
    assert!(affine_error > 10.0, "{affine_error} texels");
}

#[test]
fn filtering_calms_the_far_rows_that_one_sample_per_pixel_leaves_noisy() {
    // Far from the camera the texture's squares are finer than the pixels: one sample per
    // pixel gives black or white at random, the filters give grey.
    let image = |method: &str| {
        output(
            "texture.filtering",
            &json!({"size": [64, 48], "method": method}),
        )["image"]
            .clone()
    };
    let spread = |image: &Value| {
        let mut values = Vec::new();
        for y in 20..26 {
            for x in 0..64 {
                values.push(image[y][x][0].as_f64().expect("a channel"));
            }
        }
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        values.iter().map(|v| (v - mean).abs()).sum::<f64>() / values.len() as f64
    };
    let nearest = spread(&image("nearest"));
    for method in ["mipmap", "trilinear", "sat"] {
        let filtered = spread(&image(method));
        assert!(
            filtered < nearest / 2.0,
            "{method}: {filtered} vs nearest {nearest}"
        );
    }
}

#[test]
fn the_filtering_cli_gives_images_and_lambda_for_the_mip_maps() {
    let out = output(
        "texture.filtering",
        &json!({"texture": {"checker": 4}, "size": [8, 6], "method": "trilinear"}),
    );
    let image = out["image"].as_array().expect("rows");
    assert_eq!(image.len(), 6);
    assert!(
        image
            .iter()
            .all(|row| row.as_array().map(Vec::len) == Some(8))
    );
    // The top row looks above the horizon: the sky, and no λ.
    assert_eq!(out["image"][5][0], json!([0.72, 0.82, 0.95]));
    assert_eq!(out["lambda"][5][0], Value::Null);
    assert!(out["lambda"][0][4].is_f64());
    let out = output(
        "texture.filtering",
        &json!({"size": [8, 6], "method": "bilinear"}),
    );
    assert!(out.get("lambda").is_none());
}

#[test]
fn subdivision_reproduces_the_script_s_corner_subpatch_and_its_four_by_four_texels() {
    use stepwise_algorithms::texture::subdivision::{script_input, subdivide};
    let levels = subdivide(&script_input()).expect("the script's pixel");
    assert_eq!(levels.len() - 1, 4, "four subdivisions");
    let last = levels.last().expect("a patch");
    assert!(close(last.theta[0], 0.0, 1e-15) && close(last.theta[1], PI / 32.0, 1e-15));
    assert!(close(last.phi[0], 31.0 * PI / 64.0, 1e-15) && close(last.phi[1], FRAC_PI_2, 1e-15));
    assert_eq!(last.covered, vec![[5, 9]]);
    // The script's table: (θ, φ) -> (u, v) = (0, 0), (0, 1/16), (1/16, 1/16), (1/16, 0).
    let uv: Vec<[f64; 2]> = last.uv_corners().iter().map(|(_, uv)| *uv).collect();
    for (got, want) in uv
        .iter()
        .zip([[0.0, 0.0], [0.0, 0.0625], [0.0625, 0.0625], [0.0625, 0.0]])
    {
        assert!(
            close(got[0], want[0], 1e-12) && close(got[1], want[1], 1e-12),
            "{got:?}"
        );
    }
    // 4 x 4 texels of the 64 x 64 texture, 7 of them on the lines u = 0 and v = 0.
    let out = output(
        "texture.subdivision",
        &serde_json::to_value(script_input()).expect("json"),
    );
    let texels = Texture::SCRIPT.texels();
    let mut sum = 0.0;
    for j in 0..4 {
        for i in 0..4 {
            sum += texels.at(i, j)[0];
        }
    }
    assert!(close(
        out["value"][0].as_f64().expect("a value"),
        sum / 16.0,
        1e-6
    ));
}

#[test]
fn every_subdivision_keeps_the_pixel_s_centre_and_ends_on_it_alone() {
    use stepwise_algorithms::texture::subdivision::{MAX_LEVELS, subdivide};
    let mut rng = Rng(0x50b_d1de);
    let mut ended = 0;
    for _ in 0..300 {
        let input = InverseInput {
            pixel: [rng.real(0.0, 31.0).floor(), rng.real(0.0, 31.0).floor()],
            ..InverseInput::script()
        };
        let Ok(levels) = subdivide(&input) else {
            continue;
        };
        let target = input.pixel.map(|v| v as u32);
        for pair in levels.windows(2) {
            // Each level is a quarter of the one before and still covers the pixel's centre.
            assert!(close(
                (pair[1].theta[1] - pair[1].theta[0]) * 2.0,
                pair[0].theta[1] - pair[0].theta[0],
                1e-12
            ));
            assert!(pair[1].covered.contains(&target));
            assert!(pair[1].covered.len() <= pair[0].covered.len());
        }
        let last = levels.last().expect("a patch");
        if levels.len() <= MAX_LEVELS {
            assert_eq!(last.covered, vec![target]);
        }
        ended += 1;
    }
    assert!(ended > 50, "{ended} pixels on the octant");
}

#[test]
fn a_fine_image_interpolates_and_the_script_s_pixel_averages() {
    let texels = Texture::SCRIPT.texels();
    let footprint = |input: &InverseInput| {
        let corners = corners(input).expect("on the octant");
        filter(&texels, &corners.map(|c| [c.u, c.v]))
    };
    let script = footprint(&InverseInput::script());
    assert!(!script.bilinear && script.area > 10.0, "{}", script.area);
    let fine = InverseInput {
        pixel: [168.0, 124.0],
        resolution: 256,
        ..InverseInput::script()
    };
    let fine = footprint(&fine);
    assert!(fine.bilinear && fine.area < 1.0, "{}", fine.area);
}

#[test]
fn reflection_obeys_the_law_of_reflection_and_lands_on_the_virtual_sphere() {
    use stepwise_algorithms::texture::reflection::{ReflectionInput, reflect_pixel, sphere_uv};
    let mut rng = Rng(0x00ec_0000);
    let mut checked = 0;
    for _ in 0..500 {
        let input = ReflectionInput {
            pixel: [rng.real(0.0, 47.0).floor(), rng.real(0.0, 47.0).floor()],
            radius: rng.real(1.5, 50.0),
            ..ReflectionInput::example()
        };
        let Some(r) = reflect_pixel(&input) else {
            continue;
        };
        let (n, e, v) = (
            DVec3::from(r.normal),
            DVec3::from(r.to_eye),
            DVec3::from(r.reflected),
        );
        // Equal angles on either side of n, in the plane of n and v_e, and unit length.
        assert!(close(n.dot(v), n.dot(e), 1e-12));
        assert!(close(n.cross(e).dot(v), 0.0, 1e-12));
        assert!(close(v.length(), 1.0, 1e-12));
        let q = DVec3::from(r.hit);
        assert!(close(q.length(), input.radius, 1e-9));
        assert!(r.t >= 0.0);
        assert!((q - DVec3::from(r.point) - v * r.t).length() < 1e-9);
        checked += 1;
    }
    assert!(checked > 300);
    // The centre pixel reflects straight back: Q = (0, 0, R), the middle of the texture.
    let r = reflect_pixel(&ReflectionInput {
        pixel: [24.0, 24.0],
        ..ReflectionInput::example()
    })
    .expect("the mirror");
    assert!(r.reflected[2] > 0.99);
    // A far virtual sphere: Q's coordinate tends to v_r's own direction.
    let far = ReflectionInput {
        radius: 1000.0,
        ..ReflectionInput::example()
    };
    let r = reflect_pixel(&far).expect("the mirror");
    let direct = sphere_uv(r.reflected);
    assert!(close(r.uv[0], direct[0], 1e-3) && close(r.uv[1], direct[1], 1e-3));
}

/// A PNG `width` x `height`: red in its top half, blue in the bottom one, a white top-left pixel.
fn halves_png(width: u32, height: u32) -> Vec<u8> {
    let image = image::RgbImage::from_fn(width, height, |x, y| {
        image::Rgb(match (x, y) {
            (0, 0) => [255, 255, 255],
            (_, y) if y < height / 2 => [255, 0, 0],
            _ => [0, 0, 255],
        })
    });
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .expect("encoded");
    bytes
}

#[test]
fn an_image_s_top_is_v_one_and_its_panel_names_its_texels() {
    use stepwise_algorithms::texture::images;
    images::load("halves 30x12.png", &halves_png(30, 12)).expect("an image");
    let texture = Texture::Image("halves 30x12.png".to_owned());
    let texels = texture.texels();
    assert_eq!((texels.width, texels.height), (30, 12));
    assert_eq!(texels.nearest(0.5, 0.9), [1.0, 0.0, 0.0]);
    assert_eq!(texels.nearest(0.5, 0.1), [0.0, 0.0, 1.0]);
    // The image's top-left pixel is texel (0, h - 1): u = 0, v = 1.
    assert_eq!(texels.nearest(0.01, 0.99), [1.0; 3]);
    let panel = texels.panel("t");
    let readout = panel.readout.expect("a readout");
    assert_eq!(
        readout.text(texels.world(0.99 / 30.0, 11.5 / 12.0)),
        "u = 0.033, v = 0.958, texel (0, 11)"
    );
    assert!(
        texture
            .describe()
            .contains("halves 30x12.png (30 x 12 texels)")
    );
    assert!(texture.validated("texture").is_ok());
    let missing = Texture::Image("never opened.png".to_owned());
    let error = missing.validated("texture").expect_err("not open");
    assert!(error.to_string().contains("texture.image"), "{error}");
}

#[test]
fn every_algorithm_that_takes_a_texture_takes_an_image() {
    use stepwise_algorithms::texture::images;
    // Not square, and larger than the largest texture: averaged down to 512 x 128.
    images::load("wide halves.png", &halves_png(1024, 256)).expect("an image");
    let mut taken = Vec::new();
    for algorithm in stepwise_algorithms::registry() {
        let mut input = algorithm.example_input();
        let Some(fields) = input.as_object_mut() else {
            continue;
        };
        let Some(texture) = fields
            .values_mut()
            .find(|value| serde_json::from_value::<Texture>((*value).clone()).is_ok())
        else {
            continue;
        };
        *texture = json!({"image": "wide halves.png"});
        let id = algorithm.meta().id;
        let run = algorithm
            .input(&input)
            .and_then(|input| input.start())
            .unwrap_or_else(|error| panic!("{id}: {error}"));
        assert!(run.total_steps() > 0, "{id}");
        taken.push(id);
    }
    assert_eq!(
        taken,
        [
            "texture.mapping",
            "texture.reflection",
            "texture.subdivision",
            "texture.inverse_mapping",
            "texture.bump",
            "aa.filter",
            "texture.filtering"
        ]
    );
    let texels = Texture::Image("wide halves.png".to_owned()).texels();
    assert_eq!((texels.width, texels.height), (512, 128));
}

#[test]
fn a_wide_image_s_mip_levels_stop_halving_the_short_side_at_one_texel() {
    use stepwise_algorithms::texture::filtering::Pyramid;
    use stepwise_algorithms::texture::images;
    images::load("wide 64x8.png", &halves_png(64, 8)).expect("an image");
    let base = Texture::Image("wide 64x8.png".to_owned()).texels();
    let pyramid = Pyramid::new(&base);
    let sizes: Vec<[usize; 2]> = pyramid
        .levels
        .iter()
        .map(|level| [level.width, level.height])
        .collect();
    assert_eq!(
        sizes,
        [[64, 8], [32, 4], [16, 2], [8, 1], [4, 1], [2, 1], [1, 1]]
    );
    // A texel of level 5 stands for 32 x 8 texels of the image, not 32 x 32.
    assert_eq!(pyramid.span(5), [32.0, 8.0]);
    // The top texel is the whole image's mean: 255 red, 256 blue and one white texel of 512.
    let [r, g, b] = pyramid.levels[6].values[0].map(f64::from);
    let white = 1.0 / 512.0;
    assert!(
        (r - 0.5).abs() < 1e-5 && (g - white).abs() < 1e-5 && (b - (0.5 + white)).abs() < 1e-5,
        "{r} {g} {b}"
    );
}
