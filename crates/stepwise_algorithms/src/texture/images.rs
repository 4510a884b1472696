//! The user's own images as textures: decoded once (a PNG or JPEG, by the `image` crate or by the
//! browser), kept by name, and named by an input as `{"image": "name"}`.
//!
//! An image's pixels cannot travel in a share link or in the JSON of a run, so an input holds
//! only the name and the texels live here, beside the inputs. The app puts an image here when one
//! is dropped on it or opened; the CLI when an input names an image file. An input naming an image
//! that is not here is refused, with a message saying how to bring it. Names are kept in a form a
//! share link carries unchanged ([`link_safe`]).

use std::sync::{Arc, Mutex, PoisonError};

use image::ImageDecoder as _;

use super::{MAX_TEXELS, Texels};

/// The largest image accepted, in pixels each way.
pub const MAX_IMAGE_SIDE: u32 = 2048;

/// How many images are kept; opening one more forgets the oldest (a run keeps the texels it was
/// started with).
const KEPT: usize = 8;

/// The largest image file read, in bytes: far more than a 2048 x 2048 PNG or JPEG needs.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// Why an image could not be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ImageError {
    /// The bytes are no image the decoder knows, or a broken one.
    #[error("`{name}` cannot be decoded as a PNG or JPEG image ({reason})")]
    Undecodable {
        /// The image's name.
        name: String,
        /// The decoder's message.
        reason: String,
    },
    /// The image is larger than [`MAX_IMAGE_SIDE`] each way.
    #[error(
        "`{name}` is {width} x {height} pixels, larger than the allowed {MAX_IMAGE_SIDE} x {MAX_IMAGE_SIDE}: \
         scale it down to at most {MAX_IMAGE_SIDE} pixels each way first (a texture here is at most \
         {MAX_TEXELS} texels across, so nothing is lost)"
    )]
    TooLarge {
        /// The image's name.
        name: String,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
    },
    /// The image has no pixels.
    #[error("`{name}` has no pixels")]
    Empty {
        /// The image's name.
        name: String,
    },
}

/// An image held as a texture.
#[derive(Debug, Clone)]
pub struct LoadedImage {
    /// Its name: the file's name (or path, for the CLI) as [`link_safe`] writes it.
    pub name: String,
    /// Its size as decoded, in pixels.
    pub original: [u32; 2],
    /// Its texels: the image, bottom row first (row 0 at v = 0), reduced to at most
    /// [`MAX_TEXELS`] each way by averaging.
    pub texels: Arc<Texels>,
}

impl LoadedImage {
    /// Its size as a texture, in texels.
    pub fn size(&self) -> [usize; 2] {
        [self.texels.width, self.texels.height]
    }

    /// `photo.png (64 x 32 texels)`, or `photo.png (1024 x 768 pixels, averaged to 512 x 384
    /// texels)`.
    pub fn describe(&self) -> String {
        let [w, h] = self.original;
        let [tw, th] = self.size();
        if [w as usize, h as usize] == [tw, th] {
            format!("{} ({w} x {h} texels)", self.name)
        } else {
            format!(
                "{} ({w} x {h} pixels, averaged to {tw} x {th} texels)",
                self.name
            )
        }
    }
}

static STORE: Mutex<Vec<LoadedImage>> = Mutex::new(Vec::new());

fn with_store<T>(f: impl FnOnce(&mut Vec<LoadedImage>) -> T) -> T {
    // A panic elsewhere while the lock was held leaves a list that is still whole.
    let mut store = STORE.lock().unwrap_or_else(PoisonError::into_inner);
    f(&mut store)
}

/// `name` in the form a share link carries unchanged: ASCII letters, digits and `. _ - ( )` kept,
/// each run of spaces and commas one space (a link writes it `,`), anything else `_`; never empty.
pub fn link_safe(name: &str) -> String {
    let mut safe = String::with_capacity(name.len());
    for c in name.trim().chars() {
        if c.is_whitespace() || c == ',' {
            if !safe.ends_with(' ') {
                safe.push(' ');
            }
        } else if c.is_ascii_alphanumeric() || "._-()".contains(c) {
            safe.push(c);
        } else {
            safe.push('_');
        }
    }
    let safe = safe.trim();
    if safe.is_empty() {
        "image".to_owned()
    } else {
        safe.to_owned()
    }
}

/// Decodes `bytes` as an image and keeps it under `name` (replacing an image of that name).
pub fn load(name: &str, bytes: &[u8]) -> Result<LoadedImage, ImageError> {
    Ok(keep(decode(name, bytes)?))
}

/// Keeps an image decoded elsewhere (by the browser, whose decoders cost the web module
/// nothing): `size` = [width, height] pixels, 4 bytes each (RGBA, not premultiplied), top row
/// first.
pub fn load_rgba(name: &str, size: [u32; 2], rgba: &[u8]) -> Result<LoadedImage, ImageError> {
    Ok(keep(from_rgba(name, size, rgba)?))
}

/// The texture of `width` x `height` RGBA pixels, top row first; transparent parts over white,
/// as the image would show on paper.
fn from_rgba(
    name: &str,
    [width, height]: [u32; 2],
    rgba: &[u8],
) -> Result<LoadedImage, ImageError> {
    checked_size(name, width, height)?;
    let (w, h) = (width as usize, height as usize);
    if rgba.len() != w * h * 4 {
        return Err(ImageError::Undecodable {
            name: name.to_owned(),
            reason: format!("{} bytes are no {width} x {height} pixels", rgba.len()),
        });
    }
    let mut values = Vec::with_capacity(w * h);
    // The image's first row is its top; texel row 0 is at v = 0, the bottom.
    for row in rgba.chunks_exact(w * 4).rev() {
        values.extend(row.chunks_exact(4).map(|pixel| {
            let alpha = f32::from(pixel[3]) / 255.0;
            [pixel[0], pixel[1], pixel[2]].map(|c| f32::from(c) / 255.0 * alpha + (1.0 - alpha))
        }));
    }
    Ok(texture_of(name, [width, height], values))
}

fn keep(mut image: LoadedImage) -> LoadedImage {
    image.name = link_safe(&image.name);
    with_store(|store| {
        store.retain(|kept| kept.name != image.name);
        if store.len() >= KEPT {
            store.remove(0);
        }
        store.push(image.clone());
    });
    image
}

/// The image kept under `name` (written as the app or the CLI gave it, or link-safe).
pub fn get(name: &str) -> Option<LoadedImage> {
    let name = link_safe(name);
    with_store(|store| store.iter().find(|kept| kept.name == name).cloned())
}

/// The name of the image opened last.
pub fn latest() -> Option<String> {
    with_store(|store| store.last().map(|kept| kept.name.clone()))
}

/// Decodes `bytes` into texels, refusing what is not an image or too large an image.
pub fn decode(name: &str, bytes: &[u8]) -> Result<LoadedImage, ImageError> {
    let undecodable = |error: image::ImageError| ImageError::Undecodable {
        name: name.to_owned(),
        reason: error.to_string(),
    };
    let reader = || {
        image::ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|error| undecodable(image::ImageError::IoError(error)))
    };
    // The size is read from the header first, so that a huge image is refused before it is
    // decoded into memory.
    let (width, height) = reader()?.into_dimensions().map_err(undecodable)?;
    checked_size(name, width, height)?;
    // A photo taken upright is stored turned, with its turn in its EXIF data; the browser
    // applies it, and so must we.
    let mut decoder = reader()?.into_decoder().map_err(undecodable)?;
    let orientation = decoder
        .orientation()
        .unwrap_or(image::metadata::Orientation::NoTransforms);
    let mut image = image::DynamicImage::from_decoder(decoder).map_err(undecodable)?;
    image.apply_orientation(orientation);
    let rgba = image.to_rgba8();
    from_rgba(name, [rgba.width(), rgba.height()], rgba.as_raw())
}

fn checked_size(name: &str, width: u32, height: u32) -> Result<(), ImageError> {
    if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(ImageError::TooLarge {
            name: name.to_owned(),
            width,
            height,
        });
    }
    if width == 0 || height == 0 {
        return Err(ImageError::Empty {
            name: name.to_owned(),
        });
    }
    Ok(())
}

/// The texture of an image's texels (bottom row first), averaged down to at most
/// [`MAX_TEXELS`] each way.
fn texture_of(name: &str, original: [u32; 2], values: Vec<[f32; 3]>) -> LoadedImage {
    let [width, height] = original.map(|side| side as usize);
    let full = Texels {
        width,
        height,
        values,
    };
    let longer = width.max(height);
    let limit = MAX_TEXELS as usize;
    let texels = if longer > limit {
        // Every texture here is at most MAX_TEXELS across, which bounds each algorithm's tables
        // (a mip pyramid, a summed-area table) and its time. Each texel is the area average of
        // the image under it, as a pixel's footprint is averaged in texture.inverse_mapping.
        let [w, h] = [width, height].map(|side| (side * limit / longer).max(1));
        let mut values = Vec::with_capacity(w * h);
        for j in 0..h {
            let v = [j as f64 / h as f64, (j + 1) as f64 / h as f64];
            for i in 0..w {
                let u = [i as f64 / w as f64, (i + 1) as f64 / w as f64];
                let mean = full.weighted(&full.area_taps(u, v));
                #[allow(clippy::cast_possible_truncation, reason = "a mean of channels 0 to 1")]
                values.push(mean.map(|c| c as f32));
            }
        }
        Texels {
            width: w,
            height: h,
            values,
        }
    } else {
        full
    };
    LoadedImage {
        name: name.to_owned(),
        original,
        texels: Arc::new(texels),
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "tests")]
    #![allow(
        clippy::float_cmp,
        reason = "bytes over 255 are the same f32 both ways"
    )]
    use super::*;

    fn png(width: u32, height: u32, pixel: impl Fn(u32, u32) -> [u8; 3]) -> Vec<u8> {
        let image = image::RgbImage::from_fn(width, height, |x, y| image::Rgb(pixel(x, y)));
        let mut bytes = Vec::new();
        image
            .write_to(
                &mut std::io::Cursor::new(&mut bytes),
                image::ImageFormat::Png,
            )
            .unwrap();
        bytes
    }

    #[test]
    fn an_image_s_top_row_is_the_texture_s_last() {
        let bytes = png(3, 2, |x, y| [if y == 0 { 255 } else { 0 }, x as u8, 0]);
        let image = decode("two rows.png", &bytes).unwrap();
        assert_eq!(image.size(), [3, 2]);
        // Row 0 of the texels (v = 0) is the image's bottom row.
        assert_eq!(image.texels.values[0], [0.0, 0.0, 0.0]);
        assert_eq!(image.texels.values[3 + 2], [1.0, 2.0 / 255.0, 0.0]);
        assert_eq!(image.describe(), "two rows.png (3 x 2 texels)");
    }

    #[test]
    fn a_large_image_is_averaged_down_and_a_huge_one_refused() {
        let bytes = png(1024, 256, |x, _| if x % 2 == 0 { [255; 3] } else { [0; 3] });
        let image = decode("stripes.png", &bytes).unwrap();
        assert_eq!(image.size(), [512, 128]);
        // Each texel averages a white and a black column.
        let grey = image.texels.values[7][0];
        assert!((grey - 0.5).abs() < 0.02, "{grey}");
        let huge = png(2049, 4, |_, _| [0; 3]);
        let error = decode("huge.png", &huge).unwrap_err();
        assert!(error.to_string().contains("2049 x 4"), "{error}");
    }

    #[test]
    fn a_jpeg_is_decoded_too() {
        let image = image::RgbImage::from_fn(16, 16, |_, y| {
            image::Rgb(if y < 8 { [250, 20, 20] } else { [20, 20, 250] })
        });
        let mut bytes = Vec::new();
        image
            .write_to(
                &mut std::io::Cursor::new(&mut bytes),
                image::ImageFormat::Jpeg,
            )
            .unwrap();
        let texture = decode("photo.jpg", &bytes).unwrap();
        assert_eq!(texture.size(), [16, 16]);
        // Lossy, but red stays red at the top (v near 1) and blue at the bottom.
        let [r, _, b] = texture.texels.nearest(0.5, 0.9);
        assert!(r > 0.8 && b < 0.2, "{r} {b}");
        let [r, _, b] = texture.texels.nearest(0.5, 0.1);
        assert!(r < 0.2 && b > 0.8, "{r} {b}");
    }

    #[test]
    fn bytes_that_are_no_image_are_refused_with_the_name() {
        let error = decode("notes.txt", b"not an image at all").unwrap_err();
        assert!(matches!(error, ImageError::Undecodable { .. }));
        assert!(error.to_string().contains("`notes.txt`"), "{error}");
        // A PNG cut short.
        let bytes = png(16, 16, |_, _| [9; 3]);
        assert!(decode("cut.png", &bytes[..bytes.len() / 2]).is_err());
    }

    #[test]
    fn pixels_decoded_elsewhere_make_the_same_texture() {
        let bytes = png(3, 2, |x, y| [x as u8 * 80, y as u8 * 200, 7]);
        let decoded = decode("same.png", &bytes).unwrap();
        let rgba: Vec<u8> = (0..2)
            .flat_map(|y| (0..3).flat_map(move |x| [x * 80, y * 200, 7, 255]))
            .collect();
        let given = load_rgba("same.png", [3, 2], &rgba).unwrap();
        assert_eq!(given.texels, decoded.texels);
        assert!(load_rgba("short.png", [3, 2], &rgba[..8]).is_err());
        assert!(load_rgba("huge.png", [4096, 1], &[]).is_err());
    }

    #[test]
    fn transparent_pixels_are_white_and_names_are_made_link_safe() {
        let rgba = [0, 0, 0, 0, 255, 0, 0, 255, 0, 0, 0, 128, 9, 9, 9, 255];
        let image = load_rgba("Tom & Jerry, 100%  .png", [2, 2], &rgba).unwrap();
        assert_eq!(image.texels.values[2], [1.0; 3]);
        assert_eq!(image.texels.values[3], [1.0, 0.0, 0.0]);
        let half = image.texels.values[0][0];
        assert!((half - 0.498).abs() < 0.01, "{half}");
        assert_eq!(image.name, "Tom _ Jerry 100_ .png");
        assert!(get("Tom & Jerry, 100%  .png").is_some());
        assert_eq!(link_safe(" ,, "), "image");
        assert_eq!(link_safe("/tmp/a b.png"), "_tmp_a b.png");
    }

    #[test]
    fn the_store_keeps_the_latest_images_by_name() {
        let bytes = png(2, 2, |_, _| [1; 3]);
        load("store test a.png", &bytes).unwrap();
        load("store test b.png", &bytes).unwrap();
        assert!(get("store test a.png").is_some());
        assert!(get("store test missing.png").is_none());
    }
}
