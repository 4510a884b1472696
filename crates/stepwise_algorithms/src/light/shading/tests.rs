//! The shadings against independent references: barycentric interpolation and the lighting
//! equation evaluated with glam, at every pixel centre of random meshes.

use glam::{DVec2, DVec3};
use serde_json::{Value, json};

use super::*;
use crate::light::model::{Material, PointLight, Specular, Spot};
use crate::testing::{Rng, output_at_end};

/// The lighting equation from its definition (8.28 with one light, S = 1), with the contract's
/// conventions: a light behind the surface (N·L <= 0) adds nothing, a negative specular cosine
/// counts as 0, f_att = min(1 / (c1 + c2 d + c3 d²), 1).
pub(super) fn reference(p: DVec3, normal: DVec3, input: &ShadingInput) -> DVec3 {
    let m = &input.material;
    let light = &input.light;
    let n = normal.normalize_or_zero();
    let to_light = DVec3::from_array(light.position) - p;
    let d = to_light.length();
    let l = to_light.normalize_or_zero();
    let v = (DVec3::from_array(input.viewer) - p).normalize_or_zero();
    let (od, os) = (DVec3::from_array(m.od), DVec3::from_array(m.os));
    let ambient = DVec3::from_array(input.ambient) * m.ka * od;
    let [c1, c2, c3] = light.attenuation;
    let denominator = c1 + c2 * d + c3 * d * d;
    let f = if denominator > 0.0 {
        (1.0 / denominator).min(1.0)
    } else {
        1.0
    };
    let spot = light.spot.map_or(1.0, |s| {
        (-l.dot(DVec3::from_array(s.direction).normalize()))
            .max(0.0)
            .powf(s.p)
    });
    let ip = DVec3::from_array(light.intensity) * spot;
    let n_dot_l = n.dot(l);
    if n_dot_l <= 0.0 {
        return ambient;
    }
    let cosine = match input.specular {
        Specular::Reflection => (2.0 * n_dot_l * n - l).dot(v),
        Specular::Halfway => n.dot((l + v).normalize_or_zero()),
    };
    ambient + f * ip * (m.kd * od * n_dot_l + m.ks * os * cosine.max(0.0).powf(m.n))
}

/// A grid of `gx` x `gy` cells from `origin`, `cell` wide, its inner points moved by up to
/// `jitter` cells, random heights, each cell split along a random diagonal into two triangles
/// that run clockwise in the image (towards the viewer).
pub(super) fn grid_mesh(
    rng: &mut Rng,
    (gx, gy): (usize, usize),
    origin: [f64; 2],
    cell: f64,
    jitter: f64,
) -> TriangleMesh {
    let mut vertices = Vec::new();
    for j in 0..=gy {
        for i in 0..=gx {
            let inner = i > 0 && j > 0 && i < gx && j < gy;
            let (dx, dy) = if inner {
                (rng.real(-jitter, jitter), rng.real(-jitter, jitter))
            } else {
                (0.0, 0.0)
            };
            vertices.push([
                origin[0] + (i as f64 + dx) * cell,
                origin[1] + (j as f64 + dy) * cell,
                rng.real(-4.0, 4.0),
            ]);
        }
    }
    let at = |i: usize, j: usize| (j * (gx + 1) + i) as i64;
    let mut triangles = Vec::new();
    for j in 0..gy {
        for i in 0..gx {
            let (p00, p10, p11, p01) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if rng.bits().is_multiple_of(2) {
                triangles.push([p00, p01, p11]);
                triangles.push([p00, p11, p10]);
            } else {
                triangles.push([p00, p01, p10]);
                triangles.push([p01, p11, p10]);
            }
        }
    }
    TriangleMesh {
        vertices,
        triangles,
    }
}

/// A random material, light and viewer in front of a `width` x `height` image.
pub(super) fn random_input(rng: &mut Rng, size: [u32; 2], mesh: TriangleMesh) -> ShadingInput {
    let (w, h) = (f64::from(size[0]), f64::from(size[1]));
    let mut light = PointLight::white([rng.real(0.0, w), rng.real(0.0, h), rng.real(-40.0, -8.0)]);
    light.intensity = [rng.real(0.5, 1.5), rng.real(0.5, 1.5), rng.real(0.5, 1.5)];
    if rng.bits().is_multiple_of(3) {
        light.attenuation = [1.0, rng.real(0.0, 0.02), rng.real(0.0, 0.001)];
    }
    if rng.bits().is_multiple_of(4) {
        light.spot = Some(Spot {
            direction: [rng.real(-0.3, 0.3), rng.real(-0.3, 0.3), 1.0],
            p: rng.real(1.0, 8.0),
        });
    }
    let unit = |rng: &mut Rng| [rng.real(0.0, 1.0), rng.real(0.0, 1.0), rng.real(0.0, 1.0)];
    ShadingInput {
        width: size[0],
        height: size[1],
        mesh: MeshSource::Triangles(mesh),
        light,
        material: Material {
            ka: rng.real(0.0, 1.0),
            kd: rng.real(0.0, 1.0),
            ks: rng.real(0.0, 1.0),
            n: rng.real(1.0, 60.0),
            od: unit(rng),
            os: unit(rng),
        },
        viewer: [rng.real(0.0, w), rng.real(0.0, h), rng.real(-60.0, -10.0)],
        ambient: unit(rng),
        specular: if rng.bits().is_multiple_of(2) {
            Specular::Reflection
        } else {
            Specular::Halfway
        },
        normals: if rng.bits().is_multiple_of(2) {
            NormalRule::Faces
        } else {
            NormalRule::Edges
        },
        inspect: None,
    }
}

pub(super) fn triples(value: &Value) -> Vec<DVec3> {
    let list: Vec<[f64; 3]> = serde_json::from_value(value.clone()).expect("a list of triples");
    list.into_iter().map(DVec3::from_array).collect()
}

fn image(value: &Value) -> Vec<Vec<Option<DVec3>>> {
    let rows: Vec<Vec<Option<[f64; 3]>>> =
        serde_json::from_value(value.clone()).expect("rows of pixels");
    rows.into_iter()
        .map(|row| row.into_iter().map(|p| p.map(DVec3::from_array)).collect())
        .collect()
}

/// The barycentric weights of `p` in the projected triangle, by glam's perp dot product.
pub(super) fn weights(corners: [DVec3; 3], p: DVec2) -> [f64; 3] {
    let [a, b, c] = corners.map(DVec3::truncate);
    let whole = (b - a).perp_dot(c - a);
    [
        (c - b).perp_dot(p - b) / whole,
        (a - c).perp_dot(p - c) / whole,
        (b - a).perp_dot(p - a) / whole,
    ]
}

struct Located {
    triangle: usize,
    w: [f64; 3],
}

/// The triangle of a non-overlapping mesh whose closure holds `p`, with `p`'s weights.
fn locate(vertices: &[DVec3], triangles: &[[usize; 3]], p: DVec2) -> Option<Located> {
    triangles.iter().enumerate().find_map(|(triangle, t)| {
        let w = weights(t.map(|v| vertices[v]), p);
        w.iter()
            .all(|w| *w >= -1e-9)
            .then_some(Located { triangle, w })
    })
}

fn mesh_of(input: &ShadingInput) -> (Vec<DVec3>, Vec<[usize; 3]>) {
    let MeshSource::Triangles(mesh) = &input.mesh else {
        panic!("a typed mesh");
    };
    (
        mesh.vertices
            .iter()
            .map(|v| DVec3::from_array(*v))
            .collect(),
        mesh.triangles
            .iter()
            .map(|t| t.map(|i| i as usize))
            .collect(),
    )
}

fn random_grid_input(rng: &mut Rng) -> ShadingInput {
    let (gx, gy) = (2 + (rng.bits() % 4) as usize, 2 + (rng.bits() % 3) as usize);
    let mesh = grid_mesh(rng, (gx, gy), [2.5, 1.5], 7.0, 0.3);
    random_input(rng, [40, 32], mesh)
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).abs().max_element() <= 1e-9 * (1.0 + a.abs().max_element())
}

#[test]
fn gouraud_interpolates_the_vertex_intensities_barycentrically_at_every_pixel() {
    let mut rng = Rng(0x5eed_0001_d00d_beef);
    let mut pixels = 0;
    for _ in 0..12 {
        let input = random_grid_input(&mut rng);
        let (vertices, triangles) = mesh_of(&input);
        let output = output_at_end("shade.gouraud", &input);
        let normals = triples(&output["vertex_normals"]);
        let intensities = triples(&output["vertex_intensity"]);
        // Step 3: the model at each vertex with its normal.
        for (k, v) in vertices.iter().enumerate() {
            assert!(
                close(intensities[k], reference(*v, normals[k], &input)),
                "V{k}"
            );
        }
        for (y, row) in image(&output["image"]).iter().enumerate() {
            for (x, pixel) in row.iter().enumerate() {
                let centre = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                match (pixel, locate(&vertices, &triangles, centre)) {
                    (Some(got), Some(Located { triangle, w })) => {
                        let t = triangles[triangle];
                        let want = (0..3).map(|k| w[k] * intensities[t[k]]).sum::<DVec3>();
                        assert!(close(*got, want), "({x}, {y}): {got} vs {want}");
                        pixels += 1;
                    }
                    (Some(_), None) => panic!("({x}, {y}) is drawn outside every triangle"),
                    (None, Some(Located { w, .. })) => {
                        assert!(
                            w.iter().any(|w| *w < 1e-9),
                            "({x}, {y}) is inside but blank"
                        );
                    }
                    (None, None) => {}
                }
            }
        }
    }
    assert!(pixels > 5000, "{pixels}");
}

#[test]
fn phong_evaluates_the_model_at_the_interpolated_normalized_normal() {
    let mut rng = Rng(0x5eed_0002_cafe_f00d);
    let mut pixels = 0;
    for _ in 0..12 {
        let input = random_grid_input(&mut rng);
        let (vertices, triangles) = mesh_of(&input);
        let output = output_at_end("shade.phong", &input);
        assert!(output.get("vertex_intensity").is_none(), "Gouraud's only");
        let normals = triples(&output["vertex_normals"]);
        for (y, row) in image(&output["image"]).iter().enumerate() {
            for (x, pixel) in row.iter().enumerate() {
                let centre = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                let (Some(got), Some(Located { triangle, w })) =
                    (pixel, locate(&vertices, &triangles, centre))
                else {
                    continue;
                };
                let t = triangles[triangle];
                let z = (0..3).map(|k| w[k] * vertices[t[k]].z).sum::<f64>();
                let n = (0..3).map(|k| w[k] * normals[t[k]]).sum::<DVec3>();
                let want = reference(centre.extend(z), n.normalize(), &input);
                assert!(close(*got, want), "({x}, {y}): {got} vs {want}");
                pixels += 1;
            }
        }
    }
    assert!(pixels > 5000, "{pixels}");
}

#[test]
fn flat_shading_evaluates_the_model_once_per_face() {
    let mut rng = Rng(0x5eed_0003_0bad_cafe);
    for _ in 0..12 {
        let input = random_grid_input(&mut rng);
        let (vertices, triangles) = mesh_of(&input);
        let output = output_at_end("shade.flat", &input);
        let faces = triples(&output["face_intensity"]);
        for (face, t) in triangles.iter().enumerate() {
            let [a, b, c] = t.map(|v| vertices[v]);
            let want = reference((a + b + c) / 3.0, (b - a).cross(c - a), &input);
            assert!(
                close(faces[face], want),
                "T{face}: {} vs {want}",
                faces[face]
            );
        }
        for (y, row) in image(&output["image"]).iter().enumerate() {
            for (x, pixel) in row.iter().enumerate() {
                let centre = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                if let (Some(got), Some(Located { triangle, w })) =
                    (pixel, locate(&vertices, &triangles, centre))
                    && w.iter().all(|w| *w > 1e-9)
                {
                    assert_eq!(*got, faces[triangle], "({x}, {y})");
                }
            }
        }
    }
}

#[test]
fn back_faces_are_culled_and_the_nearest_triangle_wins() {
    let mut rng = Rng(0x5eed_0004_feed_face);
    let mut compared = 0;
    for _ in 0..20 {
        // Random triangles that overlap, at random depths; some turn away.
        let mut vertices = Vec::new();
        let mut triangles = Vec::new();
        for k in 0..6 {
            for _ in 0..3 {
                vertices.push([
                    rng.real(0.0, 32.0),
                    rng.real(0.0, 24.0),
                    rng.real(-6.0, 6.0),
                ]);
            }
            let base = 3 * i64::from(k);
            triangles.push([base, base + 1, base + 2]);
        }
        let mesh = TriangleMesh {
            vertices,
            triangles,
        };
        let input = random_input(&mut rng, [32, 24], mesh);
        let (vertices, triangles) = mesh_of(&input);
        let output = output_at_end("shade.gouraud", &input);
        let intensities = triples(&output["vertex_intensity"]);
        for (y, row) in image(&output["image"]).iter().enumerate() {
            for (x, pixel) in row.iter().enumerate() {
                let centre = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                let mut hits: Vec<(f64, DVec3, f64)> = triangles
                    .iter()
                    .filter_map(|t| {
                        let corners = t.map(|v| vertices[v]);
                        let [a, b, c] = corners;
                        // Front faces only: N_z < 0.
                        if (b - a).cross(c - a).z >= 0.0 {
                            return None;
                        }
                        let w = weights(corners, centre);
                        let margin = w.iter().copied().fold(f64::INFINITY, f64::min);
                        (margin >= -1e-9).then(|| {
                            let z = (0..3).map(|k| w[k] * corners[k].z).sum::<f64>();
                            let i = (0..3).map(|k| w[k] * intensities[t[k]]).sum::<DVec3>();
                            (z, i, margin)
                        })
                    })
                    .collect();
                hits.sort_by(|a, b| a.0.total_cmp(&b.0));
                let clear = hits.len() < 2 || hits[1].0 - hits[0].0 > 1e-6;
                match (pixel, hits.first()) {
                    (Some(got), Some((_, want, margin))) if *margin > 1e-9 && clear => {
                        assert!(close(*got, *want), "({x}, {y}): {got} vs {want}");
                        compared += 1;
                    }
                    (Some(_), None) => panic!("({x}, {y}) drawn where no front triangle is"),
                    (None, Some((_, _, margin))) => {
                        assert!(*margin < 1e-9, "({x}, {y}) is covered but blank");
                    }
                    _ => {}
                }
            }
        }
    }
    assert!(compared > 2000, "{compared}");
}

#[test]
fn phong_finds_the_highlight_that_gouraud_misses_in_a_large_triangle() {
    let input = presets::large_triangle();
    let brightest = |id: &str| {
        image(&output_at_end(id, &input)["image"])
            .iter()
            .flatten()
            .flatten()
            .map(|p| p.x)
            .fold(0.0_f64, f64::max)
    };
    let (gouraud, phong) = (brightest("shade.gouraud"), brightest("shade.phong"));
    // The highlight's specular term k_s (R·V)^n is 0.6 at its peak; at the vertices it is ~0.
    assert!(phong - gouraud > 0.4, "Gouraud {gouraud}, Phong {phong}");
    // The coarse sphere: the highlight inside one triangle.
    let input = presets::coarse_sphere();
    let fixed = fixed::Fixed::new(Mode::Phong, input.prepared().expect("valid"));
    let largest = fixed
        .difference
        .iter()
        .flatten()
        .map(|d| d[0].min(d[1]).min(d[2]))
        .fold(0.0_f64, f64::min);
    assert!(largest < -0.2, "Phong brighter by {largest}");
}

#[test]
fn the_difference_panel_is_the_difference_of_the_two_outputs() {
    for (name, input) in presets::all() {
        let gouraud = image(&output_at_end("shade.gouraud", &input)["image"]);
        let phong = image(&output_at_end("shade.phong", &input)["image"]);
        let fixed = fixed::Fixed::new(Mode::Gouraud, input.prepared().expect("valid"));
        let width = input.width as usize;
        for (at, difference) in fixed.difference.iter().enumerate() {
            let (g, p) = (
                gouraud[at / width][at % width],
                phong[at / width][at % width],
            );
            match (g, p, difference) {
                (Some(g), Some(p), Some(d)) => {
                    assert!(close(g - p, DVec3::from_array(*d)), "{name} at {at}");
                }
                (None, None, None) => {}
                other => panic!("{name} at {at}: {other:?}"),
            }
        }
    }
}

#[test]
fn the_step_count_is_known_before_the_run() {
    for (name, input) in presets::all() {
        for mode in [Mode::Flat, Mode::Gouraud, Mode::Phong] {
            let fixed = fixed::Fixed::new(mode, input.prepared().expect("valid"));
            let total = fixed.total_steps;
            let run = run::record(&std::rc::Rc::new(fixed));
            assert_eq!(run.len(), total, "{name} {mode:?}");
            assert!(total < 10_000, "{name} {mode:?}: {total} steps");
        }
    }
}

#[test]
fn the_inspected_pixel_shows_the_interpolation_and_the_model() {
    let mut input = presets::coarse_sphere();
    input.inspect = Some([27.3, 31.9]);
    let algorithm = crate::find("shade.gouraud").expect("registered");
    let mut run = algorithm
        .start(&serde_json::to_value(&input).expect("json"))
        .expect("valid");
    run.seek(3);
    let tables = run.info().tables;
    let table = &tables[0];
    assert_eq!(table.title, "lighting at pixel (27, 31)");
    let cell = |term: &str| {
        table.rows.iter().find(|row| row[0] == term).map_or_else(
            || panic!("no row {term}: {:?}", table.rows),
            |row| row[1].clone(),
        )
    };
    // The scan's value and the barycentric sum agree (to the digits shown).
    assert_eq!(cell("Σ w I_V"), cell("image (Gouraud)"));
    assert_eq!(cell("pixel centre"), "(27.5, 31.5)");
    let output = output_at_end("shade.gouraud", &input);
    let pixel: [f64; 3] = serde_json::from_value(output["image"][31][27].clone()).expect("drawn");
    assert_eq!(cell("image (Gouraud)"), fixed::v3(pixel));
    // Without a choice, the pixel where the two shadings differ most.
    input.inspect = None;
    let fixed = fixed::Fixed::new(Mode::Phong, input.prepared().expect("valid"));
    let [px, py] = fixed.inspection.pixel;
    let at = py * input.width as usize + px;
    let size = |d: &[f64; 3]| d.iter().map(|c| c.abs()).sum::<f64>();
    let here = fixed.difference[at].as_ref().map_or(0.0, size);
    assert!(fixed.difference.iter().flatten().all(|d| size(d) <= here));
}

fn base() -> Value {
    json!({
        "width": 24, "height": 20,
        "mesh": {"vertices": [[2, 2, 0], [2, 18, 0], [20, 18, 1], [20, 2, 1]],
                 "triangles": [[0, 1, 2], [0, 2, 3]]},
        "light": {"position": [10, 10, -20], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]},
        "material": {"ka": 0.2, "kd": 0.6, "ks": 0.4, "n": 10, "od": [1, 0.5, 0.2], "os": [1, 1, 1]},
        "viewer": [12, 10, -30]
    })
}

/// Sets the value at `path` (keys, or indices written as numbers).
#[test]
#[allow(clippy::too_many_lines, reason = "one case per line")]
fn bad_input_names_the_field() {
    let valid = base();
    let with = |path: &[&str], value: Value| crate::testing::with_value(&valid, path, value);
    let many_vertices: Vec<[f64; 3]> = (0..301)
        .map(|i| [f64::from(i % 20), f64::from(i / 20), 0.0])
        .collect();
    let many_triangles: Vec<[i64; 3]> = (0..601).map(|_| [0, 1, 2]).collect();
    let big: Vec<[f64; 3]> = vec![
        [-500.0, -500.0, 0.0],
        [-500.0, 600.0, 0.0],
        [600.0, -500.0, 0.0],
    ];
    let layers: Vec<[i64; 3]> = (0..120).map(|_| [0, 1, 2]).collect();
    let cases: Vec<(Value, &str, &str)> = vec![
        (with(&["width"], json!(0)), "width", "outside"),
        (with(&["height"], json!(97)), "height", "outside"),
        (
            with(&["mesh", "triangles"], json!([[0, 1, 9]])),
            "mesh.triangles[0][2]",
            "out of range",
        ),
        (
            with(&["mesh", "triangles"], json!([[0, 1, 2], [-1, 2, 3]])),
            "mesh.triangles[1][0]",
            "out of range",
        ),
        (
            with(&["mesh", "triangles"], json!([[0, 2, 2]])),
            "mesh.triangles[0]",
            "twice",
        ),
        (
            with(
                &["mesh", "vertices"],
                json!([[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 0, 0]]),
            ),
            "mesh.triangles[0]",
            "degenerate",
        ),
        (
            with(&["mesh", "triangles"], json!([])),
            "mesh.triangles",
            "at least one",
        ),
        (
            with(&["mesh", "vertices"], json!(many_vertices)),
            "mesh.vertices",
            "300",
        ),
        (
            with(&["mesh", "triangles"], json!(many_triangles)),
            "mesh.triangles",
            "600",
        ),
        (
            with(&["mesh", "vertices", "1"], json!([2, 5000, 0])),
            "mesh.vertices[1][1]",
            "",
        ),
        (
            with(
                &["mesh"],
                json!({"sphere": {"center": [10, 10, 0], "radius": 0, "polygons": 24}}),
            ),
            "mesh.sphere.radius",
            "positive",
        ),
        (
            with(
                &["mesh"],
                json!({"sphere": {"center": [10, 10, 0], "radius": -3, "polygons": 24}}),
            ),
            "mesh.sphere.radius",
            "positive",
        ),
        (
            with(
                &["mesh"],
                json!({"sphere": {"center": [10, 10, 0], "radius": 5, "polygons": 5000}}),
            ),
            "mesh.sphere.polygons",
            "300",
        ),
        (
            with(
                &["mesh"],
                json!({"terrain": [[1, 1, 0], [9, 1, 0], [5, 8, 0], [9, 1, 3]]}),
            ),
            "mesh.terrain[3]",
            "same (x, y)",
        ),
        (
            with(
                &["mesh"],
                json!({"terrain": [[1, 1, 0], [2, 2, 0], [3, 3, 1]]}),
            ),
            "mesh.terrain",
            "one line",
        ),
        (
            with(&["mesh"], json!({"terrain": [[1, 1, 0], [2, 2, 0]]})),
            "mesh.terrain",
            "at least 3",
        ),
        (with(&["mesh"], json!({"cube": 3})), "mesh", ""),
        (
            with(&["mesh"], json!({"vertices": big, "triangles": layers})),
            "mesh",
            "steps",
        ),
        (
            with(&["light", "position", "0"], json!(5000)),
            "light.position[0]",
            "",
        ),
        (
            with(&["light", "intensity", "2"], json!(-1)),
            "light.intensity[2]",
            "",
        ),
        (with(&["material", "kd"], json!(2)), "material.kd", ""),
        (with(&["viewer", "2"], json!(1e9)), "viewer[2]", ""),
        (with(&["ambient"], json!([0, 3, 0])), "ambient[1]", ""),
        (
            with(&["inspect"], json!([30, 2])),
            "inspect[0]",
            "outside the image",
        ),
        (with(&["normals"], json!("average")), "normals", ""),
        (with(&["colour"], json!(1)), "", "colour"),
    ];
    for (algorithm, _) in [("shade.flat", 0), ("shade.gouraud", 1), ("shade.phong", 2)] {
        let algorithm = crate::find(algorithm).expect("registered");
        assert!(algorithm.start(&base()).is_ok());
        for (input, field, words) in &cases {
            let error = algorithm
                .start(input)
                .err()
                .unwrap_or_else(|| panic!("{field} {words}: accepted"))
                .to_string();
            if !field.is_empty() {
                assert!(error.contains(&format!("`{field}`")), "{field}: {error}");
            }
            assert!(error.contains(words), "{field}: {error}");
        }
    }
    // NaN cannot be written in JSON; the validation names it all the same.
    let mut input: ShadingInput = serde_json::from_value(base()).expect("valid");
    if let MeshSource::Triangles(mesh) = &mut input.mesh {
        mesh.vertices[2][0] = f64::NAN;
    }
    let error = input.prepared().expect_err("refused").to_string();
    assert!(error.contains("`mesh.vertices[2][0]`"), "{error}");
    let mut input: ShadingInput = serde_json::from_value(base()).expect("valid");
    input.viewer[1] = f64::INFINITY;
    let error = input.prepared().expect_err("refused").to_string();
    assert!(error.contains("`viewer[1]`"), "{error}");
    input.viewer[1] = 0.0;
    input.inspect = Some([f64::NAN, 1.0]);
    let error = input.prepared().expect_err("refused").to_string();
    assert!(error.contains("`inspect[0]`"), "{error}");
}

#[test]
fn outputs_are_null_until_computed() {
    let input = base();
    for (id, extra) in [
        ("shade.flat", "face_intensity"),
        ("shade.gouraud", "vertex_intensity"),
        ("shade.phong", ""),
    ] {
        let algorithm = crate::find(id).expect("registered");
        let mut run = algorithm.start(&input).expect("valid");
        let output = run.output();
        assert!(
            output["vertex_normals"].is_null() && output["image"].is_null(),
            "{id}"
        );
        if extra.is_empty() {
            assert!(
                output.get("vertex_intensity").is_none() && output.get("face_intensity").is_none()
            );
        } else {
            assert!(output[extra].is_null(), "{id}");
        }
        // Two face steps, then the vertex normals: one step for flat shading, one per vertex.
        let normals_done = if id == "shade.flat" { 3 } else { 6 };
        run.seek(normals_done - 1);
        assert!(run.output()["vertex_normals"].is_null(), "{id}");
        run.seek(normals_done);
        assert_eq!(
            run.output()["vertex_normals"].as_array().map(Vec::len),
            Some(4),
            "{id}"
        );
        if !extra.is_empty() {
            assert!(run.output()[extra].is_null(), "{id}");
            // Flat: a step per front face; Gouraud: a step per vertex.
            let lit = normals_done + if id == "shade.flat" { 2 } else { 4 };
            run.seek(lit - 1);
            assert!(run.output()[extra].is_null(), "{id}");
            run.seek(lit);
            assert!(run.output()[extra].is_array(), "{id}");
        }
        run.seek(run.total_steps() - 1);
        assert!(run.output()["image"].is_null(), "{id}");
        run.seek(run.total_steps());
        let image = &run.output()["image"];
        assert_eq!(image.as_array().map(Vec::len), Some(20), "{id}");
        assert_eq!(image[0].as_array().map(Vec::len), Some(24), "{id}");
        assert!(image[0][0].is_null() && image[10][10].is_array(), "{id}");
        assert_eq!(run.output(), output_at_end(id, &input), "{id}");
    }
}

#[test]
fn every_step_has_a_scene_tables_and_narration() {
    for (name, input) in presets::all() {
        for id in ["shade.flat", "shade.gouraud", "shade.phong"] {
            let algorithm = crate::find(id).expect("registered");
            let mut run = algorithm
                .start(&serde_json::to_value(&input).expect("json"))
                .expect("valid");
            let total = run.total_steps();
            let panels = if id == "shade.flat" { 1 } else { 2 };
            for step in (0..=total).step_by((total / 40).max(1)).chain([total]) {
                run.seek(step);
                let (scene, info) = run.shown();
                assert!(!info.narration.is_empty(), "{id} {name} {step}");
                assert!(
                    !info.narration.contains("NaN"),
                    "{id} {name} {step}: {}",
                    info.narration
                );
                assert_eq!(scene.panels.len(), panels, "{id} {name}");
                assert!(
                    info.tables[0].title.starts_with("lighting at pixel"),
                    "{id} {name}"
                );
            }
        }
    }
}
