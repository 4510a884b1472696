//! The lecture script's algorithms as Stepwise steppers, one module per chapter and one file per
//! algorithm.
//!
//! Every algorithm implements [`stepwise_core::AlgorithmSpec`]; [`registry`] lists them all in the
//! order of the script, which is the order the CLI prints and the app's sidebar shows.
//!
//! ```
//! let ids: Vec<&str> = stepwise_algorithms::registry().iter().map(|a| a.meta().id).collect();
//! assert!(ids.contains(&"line.bresenham"));
//!
//! let bresenham = stepwise_algorithms::find("line.bresenham").expect("registered");
//! let mut run = bresenham.start_text(r#"{"from": [0, 0], "to": [5, 2]}"#).expect("valid input");
//! run.seek(run.total_steps());
//! assert_eq!(
//!     run.output()["pixels"],
//!     serde_json::json!([[0, 0], [1, 0], [2, 1], [3, 1], [4, 2], [5, 2]])
//! );
//! ```

pub mod aa;
pub mod clip;
pub mod color;
pub mod hidden;
pub mod light;
pub mod polygon;
pub mod projection;
pub mod raster;
pub mod ray;
pub mod sampling;
pub mod signal;
#[cfg(test)]
pub(crate) mod testing;
pub mod texture;
pub mod trace;
pub mod transform;

use stepwise_core::{Algorithm, Registered};

/// The script's chapters that have algorithms, for grouping.
pub mod chapters {
    use stepwise_core::Chapter;

    /// Chapter 2.
    pub const COLOUR: Chapter = Chapter {
        number: 2,
        title: "Light and colour",
    };
    /// Chapter 3.
    pub const TRANSFORMATIONS: Chapter = Chapter {
        number: 3,
        title: "Geometric transformations",
    };
    /// Chapter 4.
    pub const PROJECTIONS: Chapter = Chapter {
        number: 4,
        title: "Projections",
    };
    /// Chapter 5.
    pub const CLIPPING: Chapter = Chapter {
        number: 5,
        title: "Clipping",
    };
    /// Chapter 6.
    pub const SCAN_CONVERSION: Chapter = Chapter {
        number: 6,
        title: "Scan conversion",
    };
    /// Chapter 7.
    pub const HIDDEN: Chapter = Chapter {
        number: 7,
        title: "Hidden lines and surfaces",
    };
    /// Chapter 8.
    pub const LIGHTING: Chapter = Chapter {
        number: 8,
        title: "Lighting and shading",
    };
    /// Chapter 10.
    pub const RAY_TRACING: Chapter = Chapter {
        number: 10,
        title: "Ray tracing",
    };
    /// Chapter 11.
    pub const ANTIALIASING: Chapter = Chapter {
        number: 11,
        title: "Antialiasing",
    };
}

/// The algorithm the app opens with: Bresenham's line, where most lectures on rasterization start.
pub const DEFAULT_ALGORITHM: &str = "line.bresenham";

/// Every algorithm, in the order of the lecture script.
pub fn registry() -> Vec<Box<dyn Algorithm>> {
    vec![
        Registered::<color::spectrum::Spectrum>::boxed(),
        Registered::<color::cie_chart::CieChart>::boxed(),
        Registered::<color::xyz_space::XyzSpace>::boxed(),
        Registered::<color::calibration::Calibration>::boxed(),
        Registered::<color::chart_colors::ChartColors>::boxed(),
        Registered::<color::rgb_to_cmy::RgbToCmy>::boxed(),
        Registered::<color::rgb_to_hsv::RgbToHsv>::boxed(),
        Registered::<color::hsv_to_rgb::HsvToRgb>::boxed(),
        Registered::<color::hexcone_colors::HexconeColors>::boxed(),
        Registered::<color::rgb_to_yiq::RgbToYiq>::boxed(),
        Registered::<color::xyz_to_lab::XyzToLab>::boxed(),
        Registered::<color::xyz_to_luv::XyzToLuv>::boxed(),
        Registered::<transform::compose_2d::Compose2d>::boxed(),
        Registered::<transform::window_viewport::WindowViewport>::boxed(),
        Registered::<transform::compose_3d::Compose3d>::boxed(),
        Registered::<transform::flight::Flight>::boxed(),
        Registered::<transform::quaternion::QuaternionRotate>::boxed(),
        Registered::<projection::general::General>::boxed(),
        Registered::<projection::view::View>::boxed(),
        Registered::<clip::cohen_sutherland::CohenSutherland>::boxed(),
        Registered::<clip::cyrus_beck::CyrusBeck>::boxed(),
        Registered::<clip::liang_barsky::LiangBarsky>::boxed(),
        Registered::<polygon::convexity::Convexity>::boxed(),
        Registered::<clip::sutherland_hodgman::SutherlandHodgman>::boxed(),
        Registered::<clip::liang_barsky_polygon::LiangBarskyPolygon>::boxed(),
        Registered::<clip::cohen_sutherland_3d::CohenSutherland3d>::boxed(),
        Registered::<clip::liang_barsky_3d::LiangBarsky3d>::boxed(),
        Registered::<clip::homogeneous::Homogeneous>::boxed(),
        Registered::<raster::dda::Dda>::boxed(),
        Registered::<raster::bresenham::Bresenham>::boxed(),
        Registered::<raster::midpoint_circle::MidpointCircle>::boxed(),
        Registered::<raster::midpoint_ellipse::MidpointEllipse>::boxed(),
        Registered::<polygon::parity_fill::ParityFill>::boxed(),
        Registered::<polygon::left_edge_scan::LeftEdgeScan>::boxed(),
        Registered::<polygon::scanline::PolygonScanline>::boxed(),
        Registered::<hidden::backface::Backface>::boxed(),
        Registered::<hidden::appel::Appel>::boxed(),
        Registered::<hidden::zbuffer::ZBuffer>::boxed(),
        Registered::<hidden::depth_sort::DepthSort>::boxed(),
        Registered::<hidden::bsp::Bsp>::boxed(),
        Registered::<hidden::warnock::Warnock>::boxed(),
        Registered::<hidden::weiler_atherton::WeilerAtherton>::boxed(),
        Registered::<light::phong::Phong>::boxed(),
        Registered::<light::shading::Flat>::boxed(),
        Registered::<light::shading::Gouraud>::boxed(),
        Registered::<light::shading::PhongShading>::boxed(),
        Registered::<light::refraction::Refraction>::boxed(),
        Registered::<light::alpha_blend::AlphaBlend>::boxed(),
        Registered::<light::shadow::scanline::ShadowScanline>::boxed(),
        Registered::<light::shadow::volumes::ShadowVolumes>::boxed(),
        Registered::<texture::mapping::TextureMapping>::boxed(),
        Registered::<texture::reflection::ReflectionMapping>::boxed(),
        Registered::<texture::subdivision::Subdivision>::boxed(),
        Registered::<texture::inverse::InverseMapping>::boxed(),
        Registered::<texture::bump::BumpMapping>::boxed(),
        Registered::<ray::cast::RayCast>::boxed(),
        Registered::<ray::sphere::RaySphere>::boxed(),
        Registered::<ray::tree::RayTrace>::boxed(),
        Registered::<ray::slab::RayBox>::boxed(),
        Registered::<signal::convolution::Convolution>::boxed(),
        Registered::<signal::fourier::Fourier>::boxed(),
        Registered::<sampling::aliasing::Aliasing>::boxed(),
        Registered::<aa::filter::Filter>::boxed(),
        Registered::<aa::supersample::Supersample>::boxed(),
        Registered::<aa::adaptive::Adaptive>::boxed(),
        Registered::<aa::stochastic::Stochastic>::boxed(),
        Registered::<sampling::poisson_disk::PoissonDisk>::boxed(),
        Registered::<sampling::jitter::Jitter>::boxed(),
        Registered::<sampling::spectrum::Spectrum>::boxed(),
        Registered::<texture::filtering::TextureFiltering>::boxed(),
    ]
}

/// The registered algorithm with this id.
pub fn find(id: &str) -> Option<Box<dyn Algorithm>> {
    registry()
        .into_iter()
        .find(|algorithm| algorithm.meta().id == id)
}
