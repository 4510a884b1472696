//! Meshes and lights that show where the three shadings differ.

use super::{
    MeshSource, NormalRule, ShadingInput, Sphere, SphereSource, TerrainSource, TriangleMesh,
};
use crate::light::model::{Material, PointLight, Specular};

/// A reddish plastic: a diffuse colour and a white highlight.
fn plastic() -> Material {
    Material {
        ka: 0.5,
        kd: 0.8,
        ks: 0.6,
        n: 20.0,
        od: [0.85, 0.3, 0.2],
        os: [1.0, 1.0, 1.0],
    }
}

/// The sphere source about `center`.
pub fn sphere_source(center: [f64; 3], radius: f64, polygons: u32) -> MeshSource {
    MeshSource::Sphere(SphereSource {
        sphere: Sphere {
            center,
            radius,
            polygons,
        },
    })
}

/// Ten points of a hill, the nearest (smallest z) in the middle.
pub fn terrain_source() -> MeshSource {
    MeshSource::Terrain(TerrainSource {
        terrain: vec![
            [2.0, 2.0, 0.0],
            [24.0, 1.0, -2.0],
            [46.0, 3.0, 1.0],
            [10.0, 14.0, -6.0],
            [34.0, 12.0, -3.0],
            [22.0, 22.0, -9.0],
            [4.0, 30.0, 2.0],
            [40.0, 28.0, -5.0],
            [16.0, 38.0, 0.0],
            [44.0, 38.0, 2.0],
        ],
    })
}

/// A quadrilateral folded along its diagonal V1 V3 into two triangles, both clockwise in the image.
pub fn two_triangles_source() -> MeshSource {
    MeshSource::Triangles(TriangleMesh {
        vertices: vec![
            [4.0, 4.0, 8.0],
            [4.0, 36.0, 2.0],
            [40.0, 36.0, 8.0],
            [40.0, 4.0, 2.0],
        ],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
    })
}

fn input(size: [u32; 2], mesh: MeshSource, light: [f64; 3], viewer: [f64; 3]) -> ShadingInput {
    ShadingInput {
        width: size[0],
        height: size[1],
        mesh,
        light: PointLight::white(light),
        material: plastic(),
        viewer,
        ambient: [0.3, 0.3, 0.3],
        specular: Specular::Reflection,
        normals: NormalRule::Faces,
        inspect: None,
    }
}

/// A sphere of 24 polygons lit so that the highlight falls inside one large triangle, far from
/// its vertices: Gouraud shading loses it, Phong shading keeps it.
pub fn coarse_sphere() -> ShadingInput {
    input(
        [48, 48],
        sphere_source([24.0, 24.0, 0.0], 20.0, 24),
        [42.0, 52.0, -72.0],
        [24.0, 24.0, -80.0],
    )
}

/// The same light on 150 polygons: the triangles are small, Gouraud and Phong nearly agree.
pub fn fine_sphere() -> ShadingInput {
    input(
        [48, 48],
        sphere_source([24.0, 24.0, 0.0], 20.0, 150),
        [42.0, 52.0, -72.0],
        [24.0, 24.0, -80.0],
    )
}

/// A terrain of ten points lit from the upper left.
pub fn terrain() -> ShadingInput {
    input(
        [48, 40],
        terrain_source(),
        [0.0, 48.0, -40.0],
        [24.0, 20.0, -60.0],
    )
}

/// One large triangle with the light and the viewer close in front of its middle: the highlight
/// lies far from every vertex, so Gouraud shading misses it entirely.
pub fn large_triangle() -> ShadingInput {
    let mesh = MeshSource::Triangles(TriangleMesh {
        vertices: vec![[4.0, 6.0, 10.0], [24.0, 44.0, 10.0], [44.0, 6.0, 10.0]],
        triangles: vec![[0, 1, 2]],
    });
    input([48, 48], mesh, [24.0, 19.0, -20.0], [24.0, 19.0, -20.0])
}

/// Two triangles typed in, folded along their shared edge.
pub fn two_triangles() -> ShadingInput {
    input(
        [44, 40],
        two_triangles_source(),
        [30.0, 30.0, -30.0],
        [22.0, 20.0, -60.0],
    )
}

/// The presets with names, the most telling first.
pub fn all() -> Vec<(&'static str, ShadingInput)> {
    vec![
        (
            "coarse sphere: highlight inside a triangle",
            coarse_sphere(),
        ),
        ("finer sphere (150 polygons)", fine_sphere()),
        ("terrain of 10 points", terrain()),
        ("one large triangle", large_triangle()),
        ("two triangles typed in", two_triangles()),
    ]
}
