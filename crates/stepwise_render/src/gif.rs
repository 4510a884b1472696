//! Frames to an animated GIF with the `gif` crate (its `NeuQuant` quantizer picks each frame's
//! palette). Shared by the raster backend and by the browser, which draws the frames itself.

use crate::RenderError;

/// One frame's pixels: 4 bytes (straight RGBA) per pixel, top row first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RgbaFrame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 4` bytes.
    pub pixels: Vec<u8>,
}

impl RgbaFrame {
    /// `self` on a `width` x `height` canvas of `background`, anchored top-left (cut where larger).
    fn framed(&self, width: u32, height: u32, background: [u8; 4]) -> Vec<u8> {
        let (w, h) = (width as usize, height as usize);
        let mut pixels = background.repeat(w * h);
        let own_width = self.width as usize;
        for (row, source) in self.pixels.chunks_exact(own_width * 4).take(h).enumerate() {
            let columns = own_width.min(w) * 4;
            pixels[row * w * 4..row * w * 4 + columns].copy_from_slice(&source[..columns]);
        }
        pixels
    }
}

/// Encodes `frames` as an endlessly looping animated GIF, `frame_ms` milliseconds per frame.
/// Frames of other sizes than the first are drawn at its size on `background`, anchored top-left.
pub fn encode_gif(
    frames: &[RgbaFrame],
    frame_ms: u32,
    background: [u8; 4],
) -> Result<Vec<u8>, RenderError> {
    let first = frames.first().ok_or(RenderError::NoFrames)?;
    let too_large = || RenderError::TooLarge {
        width: u64::from(first.width),
        height: u64::from(first.height),
        limit: u32::from(u16::MAX),
    };
    let width = u16::try_from(first.width).map_err(|_| too_large())?;
    let height = u16::try_from(first.height).map_err(|_| too_large())?;
    let encode = |error: gif::EncodingError| RenderError::Encode(error.to_string());
    let mut bytes = Vec::new();
    {
        let mut encoder = gif::Encoder::new(&mut bytes, width, height, &[]).map_err(encode)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(encode)?;
        // GIF delays count hundredths of a second.
        let delay = u16::try_from(frame_ms.div_ceil(10)).unwrap_or(u16::MAX);
        for frame in frames {
            let mut pixels = if (frame.width, frame.height) == (first.width, first.height)
                && frame.pixels.len() == frame.width as usize * frame.height as usize * 4
            {
                frame.pixels.clone()
            } else {
                frame.framed(first.width, first.height, background)
            };
            // Speed 10 of 30: good colours for the few flat colours of a scene, still fast.
            let mut gif_frame = gif::Frame::from_rgba_speed(width, height, &mut pixels, 10);
            gif_frame.delay = delay;
            encoder.write_frame(&gif_frame).map_err(encode)?;
        }
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_of_other_sizes_are_framed_on_the_background() {
        let red = RgbaFrame {
            width: 2,
            height: 1,
            pixels: [255, 0, 0, 255].repeat(2),
        };
        assert_eq!(
            red.framed(3, 2, [9, 9, 9, 255]),
            [
                [255, 0, 0, 255],
                [255, 0, 0, 255],
                [9, 9, 9, 255],
                [9, 9, 9, 255],
                [9, 9, 9, 255],
                [9, 9, 9, 255]
            ]
            .concat()
        );
        let gif = encode_gif(&[red.clone(), red], 400, [0; 4]).expect("a gif");
        assert_eq!(&gif[..6], b"GIF89a");
        assert!(matches!(
            encode_gif(&[], 400, [0; 4]),
            Err(RenderError::NoFrames)
        ));
    }
}
