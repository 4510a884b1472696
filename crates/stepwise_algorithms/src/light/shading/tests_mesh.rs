//! The meshes and the scan rule: the sphere's grid and orientation, the terrain's Delaunay
//! property, vertex normals against glam, and every pixel covered exactly once.

use glam::{DVec2, DVec3};

use stepwise_core::Edit;

use super::mesh::{SphereGrid, sphere, terrain};
use super::scan::{Corner, Coverage, TriangleScan, scan_mesh};
use super::tests::{grid_mesh, random_input, triples, weights};
use super::*;
use crate::testing::{Rng, output_at_end};

#[test]
fn the_uv_sphere_has_the_asked_polygons_facing_out() {
    for asked in [6, 10, 24, 50, 150, 300] {
        let grid = SphereGrid::about(asked);
        // About as many as asked: within one band's worth.
        assert!(
            grid.polygons().abs_diff(asked as usize) <= grid.bands,
            "{asked}: {grid:?}"
        );
        let center = [3.0, -2.0, 5.0];
        let (vertices, triangles) = sphere(center, 7.0, grid);
        assert_eq!(vertices.len(), grid.vertices());
        assert_eq!(triangles.len(), grid.triangles());
        let c = DVec3::from_array(center);
        for v in &vertices {
            assert!(((DVec3::from_array(*v) - c).length() - 7.0).abs() < 1e-12);
        }
        for t in &triangles {
            let [a, b, d] = t.map(|i| DVec3::from_array(vertices[i]));
            let normal = (b - a).cross(d - a);
            assert!(normal.length() > 1e-9, "{asked}: degenerate {t:?}");
            // Outward: the normal points away from the centre.
            assert!(
                normal.dot((a + b + d) / 3.0 - c) > 0.0,
                "{asked}: {t:?} faces in"
            );
        }
        // Closed: every edge is shared by exactly two triangles, once in each direction.
        let mut edges = std::collections::HashMap::new();
        for t in &triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        for ((a, b), count) in &edges {
            assert_eq!(*count, 1);
            assert_eq!(edges.get(&(*b, *a)), Some(&1), "{asked}: edge {a}-{b}");
        }
    }
    // 24 polygons: 3 bands of 8, so a polygon (not a vertex) faces the viewer.
    assert_eq!(
        SphereGrid::about(24),
        SphereGrid {
            bands: 3,
            sectors: 8
        }
    );
}

/// Twice the signed area of the projection, counter-clockwise positive.
fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// Whether `d` lies strictly inside the circle through `a`, `b`, `c` (counter-clockwise): the
/// sign of the in-circle determinant, with a tolerance for rounding.
fn in_circle(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let rows = [a - d, b - d, c - d].map(|p| [p.x, p.y, p.length_squared()]);
    let det = rows[0][0] * (rows[1][1] * rows[2][2] - rows[1][2] * rows[2][1])
        - rows[0][1] * (rows[1][0] * rows[2][2] - rows[1][2] * rows[2][0])
        + rows[0][2] * (rows[1][0] * rows[2][1] - rows[1][1] * rows[2][0]);
    let scale = rows.iter().flatten().fold(1.0_f64, |m, v| m.max(v.abs()));
    det > 1e-9 * scale * scale
}

/// The convex hull's area by Andrew's monotone chain.
fn hull_area(points: &[DVec2]) -> f64 {
    let mut sorted = points.to_vec();
    sorted.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let mut hull: Vec<DVec2> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &DVec2>> = if pass == 0 {
            Box::new(sorted.iter())
        } else {
            Box::new(sorted.iter().rev())
        };
        for p in iter {
            while hull.len() >= start + 2
                && orient(hull[hull.len() - 2], hull[hull.len() - 1], *p) <= 0.0
            {
                hull.pop();
            }
            hull.push(*p);
        }
        hull.pop();
    }
    (0..hull.len())
        .map(|k| hull[k].perp_dot(hull[(k + 1) % hull.len()]))
        .sum::<f64>()
        / 2.0
}

#[test]
fn the_terrain_is_a_delaunay_triangulation_of_the_hull_facing_the_viewer() {
    let mut rng = Rng(0x0de1_a0a7_0000_0001);
    for round in 0..60 {
        let count = 4 + (rng.bits() % 37) as usize;
        let points: Vec<[f64; 3]> = (0..count)
            .map(|_| {
                // Half of the rounds on a coarse lattice: cocircular and collinear points.
                if round % 2 == 0 {
                    [
                        rng.real(0.0, 48.0),
                        rng.real(0.0, 40.0),
                        rng.real(-5.0, 5.0),
                    ]
                } else {
                    [
                        (rng.bits() % 9) as f64 * 5.0,
                        (rng.bits() % 7) as f64 * 5.0,
                        rng.real(-5.0, 5.0),
                    ]
                }
            })
            .collect();
        let Ok(triangles) = terrain(&points) else {
            // Repeated (x, y) on the lattice are refused; the refusal is tested elsewhere.
            continue;
        };
        let flat: Vec<DVec2> = points.iter().map(|p| DVec2::new(p[0], p[1])).collect();
        let mut area = 0.0;
        for t in &triangles {
            let [a, b, c] = t.map(|i| flat[i]);
            // Clockwise in the image: the normal points to the viewer (negative z).
            let o = orient(a, b, c);
            assert!(o < 0.0, "round {round}: {t:?} runs counter-clockwise");
            let normal = mesh::face_normal(&points, *t);
            assert!(normal[2] < 0.0);
            area -= o / 2.0;
            for (k, d) in flat.iter().enumerate() {
                if !t.contains(&k) {
                    assert!(
                        !in_circle(a, c, b, *d),
                        "round {round}: V{k} inside {t:?}'s circle"
                    );
                }
            }
        }
        let hull = hull_area(&flat);
        assert!(
            (area - hull).abs() <= 1e-9 * hull.max(1.0),
            "round {round}: {area} vs {hull}"
        );
    }
}

#[test]
fn vertex_normals_are_the_normalized_sums_at_unit_length() {
    let mut rng = Rng(0x0de1_a0a7_0000_0002);
    for round in 0..20 {
        let mesh = grid_mesh(&mut rng, (3, 3), [2.0, 2.0], 8.0, 0.35);
        let mut input = random_input(&mut rng, [32, 32], mesh.clone());
        for rule in [NormalRule::Faces, NormalRule::Edges] {
            input.normals = rule;
            let output = output_at_end("shade.gouraud", &input);
            let normals = triples(&output["vertex_normals"]);
            let vertices: Vec<DVec3> = mesh
                .vertices
                .iter()
                .map(|v| DVec3::from_array(*v))
                .collect();
            let mut sums = vec![DVec3::ZERO; vertices.len()];
            for t in &mesh.triangles {
                let t = t.map(|i| i as usize);
                for k in 0..3 {
                    let here = vertices[t[k]];
                    let (next, previous) = (vertices[t[(k + 1) % 3]], vertices[t[(k + 2) % 3]]);
                    let cross = (next - here).cross(previous - here);
                    sums[t[k]] += match rule {
                        NormalRule::Faces => cross.normalize(),
                        NormalRule::Edges => cross,
                    };
                }
            }
            for (k, (got, sum)) in normals.iter().zip(&sums).enumerate() {
                assert!(
                    (got.length() - 1.0).abs() < 1e-12,
                    "round {round} {rule:?} V{k}"
                );
                assert!(
                    (*got - sum.normalize()).length() < 1e-12,
                    "round {round} {rule:?} V{k}"
                );
            }
        }
    }
}

#[test]
fn every_pixel_is_covered_exactly_once_across_shared_edges() {
    let mut rng = Rng(0x0de1_a0a7_0000_0003);
    for round in 0..40 {
        // On even rounds the vertices sit on pixel centres and edges run through them.
        let (origin, jitter) = if round % 2 == 0 {
            ([3.5, 2.5], 0.0)
        } else {
            ([3.0 + rng.real(0.0, 1.0), 2.0 + rng.real(0.0, 1.0)], 0.4)
        };
        let (gx, gy) = (2 + (rng.bits() % 6) as usize, 2 + (rng.bits() % 5) as usize);
        let cell = if round % 2 == 0 {
            4.0
        } else {
            rng.real(2.0, 6.0)
        };
        let mut mesh = grid_mesh(&mut rng, (gx, gy), origin, cell, jitter);
        if round % 4 == 0 {
            // Fans of triangles around a vertex on a pixel centre and around a pixel corner,
            // with spokes along the axes and the diagonals through pixel centres.
            mesh = TriangleMesh {
                vertices: Vec::new(),
                triangles: Vec::new(),
            };
            for (centre, spokes) in [([20.5, 20.5], 8), ([36.0, 12.0], 6), ([10.0, 30.5], 5)] {
                let base = mesh.vertices.len() as i64;
                mesh.vertices.push([centre[0], centre[1], 0.0]);
                for k in 0..spokes {
                    let angle = -std::f64::consts::TAU * f64::from(k) / f64::from(spokes);
                    let (x, y) = (4.0 * angle.cos(), 4.0 * angle.sin());
                    mesh.vertices
                        .push([centre[0] + x.round(), centre[1] + y.round(), 1.0]);
                }
                for k in 0..i64::from(spokes) {
                    let next = (k + 1) % i64::from(spokes);
                    mesh.triangles.push([base, base + 1 + k, base + 1 + next]);
                }
            }
        }
        let (width, height) = (48, 40);
        let scans: Vec<TriangleScan> = mesh
            .triangles
            .iter()
            .map(|t| {
                let corners = t.map(|i| {
                    let [x, y, z] = mesh.vertices[i as usize];
                    Corner {
                        vertex: i as usize,
                        x,
                        y,
                        values: [z, 0.0, 0.0, 0.0],
                    }
                });
                TriangleScan::new(corners, height)
            })
            .collect();
        let mut coverage = Coverage::default();
        scan_mesh(&scans, width, height, &mut coverage);
        let mut count = vec![0; width * height];
        for (_, x, y) in &coverage.pixels {
            count[y * width + x] += 1;
        }
        for y in 0..height {
            for x in 0..width {
                let centre = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                let margins: Vec<f64> = mesh
                    .triangles
                    .iter()
                    .map(|t| {
                        let corners = t.map(|i| DVec3::from_array(mesh.vertices[i as usize]));
                        let w = weights(corners, centre);
                        w.iter().copied().fold(f64::INFINITY, f64::min)
                    })
                    .collect();
                let inside = margins.iter().any(|m| *m > 1e-9);
                let touching = margins.iter().any(|m| *m >= -1e-9);
                let n = count[y * width + x];
                assert!(n <= 1, "round {round}: ({x}, {y}) drawn {n} times");
                if inside {
                    assert_eq!(n, 1, "round {round}: ({x}, {y}) is inside but not drawn");
                }
                if !touching {
                    assert_eq!(n, 0, "round {round}: ({x}, {y}) is outside but drawn");
                }
            }
        }
        if round % 2 == 0 && round % 4 != 0 {
            // The grid on pixel centres covers the half-open rectangle exactly.
            let (x0, y0) = (origin[0], origin[1]);
            let (x1, y1) = (x0 + gx as f64 * cell, y0 + gy as f64 * cell);
            for y in 0..height {
                for x in 0..width {
                    let (cx, cy) = (x as f64 + 0.5, y as f64 + 0.5);
                    let want = usize::from(x0 <= cx && cx < x1 && y0 <= cy && cy < y1);
                    assert_eq!(count[y * width + x], want, "round {round}: ({x}, {y})");
                }
            }
        }
    }
}

#[test]
fn spheres_and_terrains_run_through_the_json_mesh_sources() {
    let input = presets::terrain();
    let output = output_at_end("shade.phong", &input);
    assert_eq!(triples(&output["vertex_normals"]).len(), 10);
    let input = presets::fine_sphere();
    let grid = SphereGrid::about(150);
    let output = output_at_end("shade.gouraud", &input);
    assert_eq!(triples(&output["vertex_normals"]).len(), grid.vertices());
    assert_eq!(triples(&output["vertex_intensity"]).len(), grid.vertices());
    // The links and the editor switch between the kinds.
    let mut input = presets::coarse_sphere();
    let mut writer = stepwise_core::edit::LinkWriter::default();
    input.edit(&mut writer);
    let mut params = writer.params.clone();
    for (key, value) in &mut params {
        if key == "mesh" {
            *value = "terrain".to_owned();
        }
    }
    params.retain(|(key, _)| !["sc", "sr", "sn"].contains(&key.as_str()));
    params.push(("tp".to_owned(), "1,1,0;9,1,0;5,8,-1".to_owned()));
    stepwise_core::edit::LinkReader::read(&params, &mut input).expect("reads");
    assert_eq!(
        input.mesh,
        MeshSource::Terrain(TerrainSource {
            terrain: vec![[1.0, 1.0, 0.0], [9.0, 1.0, 0.0], [5.0, 8.0, -1.0]]
        })
    );
}
