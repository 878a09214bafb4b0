//! An image as 8-bit RGB pixels, row by row from the top left: what `render --camera`
//! writes and what `compare` reads from a student's ray tracer.
//!
//! Written as PNG or as PPM P3 the way The Ray Tracer Challenge's canvas_to_ppm writes it
//! (chapter 2): the header `P3`, the width and height, 255; then every channel's value,
//! lines of at most 70 characters, a line never splitting a number, and a final newline.
//! Read back from PPM P3 (comments, any whitespace, any maximum up to 65535, each value
//! scaled to 0–255 by rounding), PPM P6 (one or two bytes a channel) and PNG (8 or 16 bits,
//! RGB, RGBA, grey or grey with alpha, palette; alpha is dropped). The header's size is
//! checked against [`MAX_PIXELS`] before any pixel is stored, so no header can claim the
//! memory.

use std::fmt;

/// The most pixels an image read may have: a camera's largest image (4096 × 4096).
pub const MAX_PIXELS: u64 = 4096 * 4096;

/// The longest line canvas_to_ppm writes.
const PPM_LINE: usize = 70;

/// An image's pixels, 8-bit RGB, row by row from the top left.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Raster {
    /// In pixels.
    pub width: u32,
    /// In pixels.
    pub height: u32,
    /// width × height × 3 bytes.
    pub rgb: Vec<u8>,
}

/// Why an image was not read: the sentence names the place in the file when there is one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RasterError {
    /// Neither PPM (P3, P6) nor PNG.
    NotAnImage,
    /// The header claims more pixels than [`MAX_PIXELS`]: its width and height as written.
    TooLarge {
        /// The width as written.
        width: String,
        /// The height as written.
        height: String,
    },
    /// The file ends before its last pixel: how many values were read of how many.
    Truncated {
        /// The values read.
        read: u64,
        /// The values the header announces.
        expected: u64,
    },
    /// A P3 or P6 header or value that is not what the format allows, at line and column.
    Malformed {
        /// From 1.
        line: usize,
        /// From 1.
        column: usize,
        /// What is wrong there.
        what: String,
    },
    /// A P6 sample that is not what the format allows: its byte offset in the file, its
    /// pixel (column, row) and channel.
    Sample {
        /// The byte offset in the file, from 0.
        offset: usize,
        /// The pixel's column and row, from 0.
        pixel: [u64; 2],
        /// 0, 1 or 2: red, green or blue.
        channel: usize,
        /// What is wrong with it.
        what: String,
    },
    /// Bytes after a P6's last pixel: where they start, and what the message says.
    After {
        /// The byte offset where they start.
        offset: usize,
        /// The message.
        what: String,
    },
    /// A PNG the decoder refused.
    Png(String),
}

/// A channel's name, as a message names it.
fn channel_text(channel: usize) -> String {
    match channel {
        0 => tr!("red"),
        1 => tr!("green"),
        _ => tr!("blue"),
    }
}

impl fmt::Display for RasterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let text = match self {
            RasterError::NotAnImage => {
                tr!("not an image raysteps reads: give a PPM (P3 or P6) or a PNG file")
            }
            RasterError::TooLarge { width, height } => tr!(
                "the image claims {width} × {height} pixels, more than the {side} × {side} a camera may have; give the image at the camera's size",
                width,
                height,
                side = 4096
            ),
            RasterError::Truncated { read, expected } => tr!(
                "the image ends after {read} of its {expected} channel values; write the whole image (and close the file before reading it)",
                read,
                expected
            ),
            RasterError::Malformed { line, column, what } => {
                tr!("line {line}, column {column}: {what}", line, column, what)
            }
            RasterError::Sample {
                offset,
                pixel,
                channel,
                what,
            } => tr!(
                "byte {offset}, the {channel} of pixel ({x}, {y}): {what}",
                offset,
                channel = channel_text(*channel),
                x = pixel[0],
                y = pixel[1],
                what
            ),
            RasterError::After { offset, what } => tr!("byte {offset}: {what}", offset, what),
            RasterError::Png(e) => tr!(
                "the PNG cannot be decoded ({reason}); save it again as an 8-bit RGB PNG",
                reason = e
            ),
        };
        f.write_str(&text)
    }
}

impl std::error::Error for RasterError {}

impl Raster {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Raster {
        Raster {
            width,
            height,
            rgb: vec![0; width as usize * height as usize * 3],
        }
    }

    /// The pixel in column `x`, row `y`.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = (y as usize * self.width as usize + x as usize) * 3;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// Sets the pixel in column `x`, row `y`.
    pub fn set(&mut self, x: u32, y: u32, c: [u8; 3]) {
        let i = (y as usize * self.width as usize + x as usize) * 3;
        self.rgb[i..i + 3].copy_from_slice(&c);
    }

    /// The image as PPM P3, as the book's canvas_to_ppm writes it.
    pub fn to_ppm(&self) -> Vec<u8> {
        let mut out = format!("P3\n{} {}\n255\n", self.width, self.height).into_bytes();
        for row in self.rgb.chunks(self.width.max(1) as usize * 3) {
            // Each row starts a line; a line takes values while they fit in 70 characters.
            let mut line = 0;
            for v in row {
                let text = v.to_string();
                if line > 0 && line + 1 + text.len() > PPM_LINE {
                    out.push(b'\n');
                    line = 0;
                }
                if line > 0 {
                    out.push(b' ');
                    line += 1;
                }
                out.extend_from_slice(text.as_bytes());
                line += text.len();
            }
            out.push(b'\n');
        }
        out
    }

    /// The image as PNG (8-bit RGB, the same bytes on every run).
    pub fn to_png(&self) -> Vec<u8> {
        png_bytes(self.width, self.height, &self.rgb)
    }

    /// Reads a PPM (P3 or P6) or PNG image.
    pub fn read(bytes: &[u8]) -> Result<Raster, RasterError> {
        match bytes {
            [b'P', b'3', ..] => read_ppm(bytes, false),
            [b'P', b'6', ..] => read_ppm(bytes, true),
            [0x89, b'P', b'N', b'G', ..] => read_png(bytes),
            _ => Err(RasterError::NotAnImage),
        }
    }
}

/// 8-bit RGB pixels as PNG, compressed fast (a few milliseconds), the same bytes on every
/// run: the one encoder of the figures, the camera images and `compare`'s pictures.
pub fn png_bytes(width: u32, height: u32, rgb: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header().expect("a PNG header into memory");
    writer.write_image_data(rgb).expect("PNG data into memory");
    writer.finish().expect("a PNG into memory");
    out
}

/// A cursor over a PPM's bytes that knows its line and column.
struct Cursor<'a> {
    bytes: &'a [u8],
    at: usize,
    line: usize,
    line_start: usize,
}

impl<'a> Cursor<'a> {
    fn place(&self) -> (usize, usize) {
        (self.line, self.at - self.line_start + 1)
    }

    fn malformed(&self, what: impl Into<String>) -> RasterError {
        let (line, column) = self.place();
        RasterError::Malformed {
            line,
            column,
            what: what.into(),
        }
    }

    fn advance(&mut self) {
        if self.bytes[self.at] == b'\n' {
            self.line += 1;
            self.line_start = self.at + 1;
        }
        self.at += 1;
    }

    /// Skips whitespace and `#` comments (to the end of their line).
    fn skip_blank(&mut self) {
        while self.at < self.bytes.len() {
            match self.bytes[self.at] {
                b' ' | b'\t' | b'\n' | b'\r' | 0x0b | 0x0c => self.advance(),
                b'#' => {
                    while self.at < self.bytes.len() && self.bytes[self.at] != b'\n' {
                        self.advance();
                    }
                }
                _ => break,
            }
        }
    }

    /// The next unsigned decimal number, with its digits as written (for a message to
    /// quote a number past u64 as it is), or None at the end of the file.
    fn number(&mut self, what: &str) -> Result<Option<(u64, &'a [u8])>, RasterError> {
        self.skip_blank();
        if self.at >= self.bytes.len() {
            return Ok(None);
        }
        let start = self.place();
        let from = self.at;
        let mut value: u64 = 0;
        while self.at < self.bytes.len() && self.bytes[self.at].is_ascii_digit() {
            value = value
                .saturating_mul(10)
                .saturating_add(u64::from(self.bytes[self.at] - b'0'));
            self.advance();
        }
        let ends_well = self.at >= self.bytes.len()
            || matches!(
                self.bytes[self.at],
                b' ' | b'\t' | b'\n' | b'\r' | 0x0b | 0x0c | b'#'
            );
        if self.at == from || !ends_well {
            return Err(RasterError::Malformed {
                line: start.0,
                column: start.1,
                what: tr!(
                    "{what} must be a whole number written in digits",
                    what = value_text(what)
                ),
            });
        }
        Ok(Some((value, &self.bytes[from..self.at])))
    }
}

/// Digits as a message quotes them: as written, shortened past 30.
fn digits_text(digits: &[u8]) -> String {
    let text = String::from_utf8_lossy(digits);
    if text.len() > 30 {
        format!("{}…", &text[..30])
    } else {
        text.into_owned()
    }
}

/// A header field or sample of a PPM, as a message names it.
fn value_text(what: &str) -> String {
    match what {
        "the width" => tr!("the width"),
        "the height" => tr!("the height"),
        "the maximum value" => tr!("the maximum value"),
        "a channel value" => tr!("a channel value"),
        other => other.to_owned(),
    }
}

fn read_ppm(bytes: &[u8], binary: bool) -> Result<Raster, RasterError> {
    let mut c = Cursor {
        bytes,
        at: 2,
        line: 1,
        line_start: 0,
    };
    let mut header = [(0u64, &b""[..]); 3];
    for (k, what) in ["the width", "the height", "the maximum value"]
        .into_iter()
        .enumerate()
    {
        header[k] = c.number(what)?.ok_or_else(|| {
            c.malformed(tr!("the file ends before {what}", what = value_text(what)))
        })?;
    }
    let [
        (width, width_digits),
        (height, height_digits),
        (maximum, maximum_digits),
    ] = header;
    if width == 0 || height == 0 {
        return Err(c.malformed(tr!("the image has no pixel (a width or height of 0)")));
    }
    if width.saturating_mul(height) > MAX_PIXELS || width > u64::from(u32::MAX) {
        return Err(RasterError::TooLarge {
            width: digits_text(width_digits),
            height: digits_text(height_digits),
        });
    }
    if !(1..=65535).contains(&maximum) {
        return Err(c.malformed(tr!(
            "the maximum value is {maximum}; PPM allows 1 to 65535",
            maximum = digits_text(maximum_digits)
        )));
    }
    let expected = width * height * 3;
    let mut rgb = Vec::with_capacity(expected as usize);
    let scale = |v: u64| ((v * 255 + maximum / 2) / maximum) as u8;
    // The pixel and channel of sample k, for a message.
    let pixel_of = |k: u64| [k / 3 % width, k / 3 / width];
    if binary {
        // One whitespace byte after the maximum, then the samples.
        if c.at >= bytes.len() {
            return Err(RasterError::Truncated { read: 0, expected });
        }
        let start = c.at + 1;
        let data = &bytes[start..];
        let size = if maximum < 256 { 1 } else { 2 };
        let available = (data.len() / size) as u64;
        if available < expected {
            return Err(RasterError::Truncated {
                read: available,
                expected,
            });
        }
        for k in 0..expected as usize {
            let v = if size == 1 {
                u64::from(data[k])
            } else {
                u64::from(data[2 * k]) << 8 | u64::from(data[2 * k + 1])
            };
            if v > maximum {
                return Err(RasterError::Sample {
                    offset: start + k * size,
                    pixel: pixel_of(k as u64),
                    channel: k % 3,
                    what: tr!("a value of {v}, above the maximum {maximum}", v, maximum),
                });
            }
            rgb.push(scale(v));
        }
        // Nothing after the last pixel but a line's end.
        let rest = &data[expected as usize * size..];
        if !rest.iter().all(u8::is_ascii_whitespace) {
            return Err(RasterError::After {
                offset: start + expected as usize * size,
                what: tr!(
                    "{count} bytes follow the last pixel of the {width} × {height} image; write exactly the pixels its header gives",
                    count = rest.len(),
                    width,
                    height
                ),
            });
        }
    } else {
        for read in 0..expected {
            let (line, column) = {
                c.skip_blank();
                c.place()
            };
            let (v, digits) = c
                .number("a channel value")?
                .ok_or(RasterError::Truncated { read, expected })?;
            if v > maximum {
                let [x, y] = pixel_of(read);
                return Err(RasterError::Malformed {
                    line,
                    column,
                    what: tr!(
                        "the {channel} of pixel ({x}, {y}) is {v}, above the maximum {maximum}",
                        channel = channel_text((read % 3) as usize),
                        x,
                        y,
                        v = digits_text(digits),
                        maximum
                    ),
                });
            }
            rgb.push(scale(v));
        }
        c.skip_blank();
        if c.at < bytes.len() {
            return Err(c.malformed(if bytes[c.at].is_ascii_digit() {
                tr!(
                    "more values than the {width} × {height} pixels the header gives; write exactly width × height × 3 values",
                    width,
                    height
                )
            } else {
                tr!("text after the last pixel's values; end the file after them")
            }));
        }
    }
    Ok(Raster {
        width: width as u32,
        height: height as u32,
        rgb,
    })
}

fn read_png(bytes: &[u8]) -> Result<Raster, RasterError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::normalize_to_color8());
    let mut reader = decoder
        .read_info()
        .map_err(|e| RasterError::Png(e.to_string()))?;
    let (width, height) = {
        let info = reader.info();
        (u64::from(info.width), u64::from(info.height))
    };
    if width.saturating_mul(height) > MAX_PIXELS {
        return Err(RasterError::TooLarge {
            width: width.to_string(),
            height: height.to_string(),
        });
    }
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| RasterError::Png("its size overflows".into()))?;
    let mut buffer = vec![0; size];
    let frame = reader
        .next_frame(&mut buffer)
        .map_err(|e| RasterError::Png(e.to_string()))?;
    let data = &buffer[..frame.buffer_size()];
    let channels = frame.color_type.samples();
    let mut rgb = Vec::with_capacity((width * height * 3) as usize);
    for row in data.chunks(frame.line_size).take(height as usize) {
        for p in row[..width as usize * channels].chunks(channels) {
            match channels {
                1 | 2 => rgb.extend_from_slice(&[p[0]; 3]),
                _ => rgb.extend_from_slice(&p[..3]),
            }
        }
    }
    Ok(Raster {
        width: width as u32,
        height: height as u32,
        rgb,
    })
}
