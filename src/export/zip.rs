//! A small zip writer (PKWARE's APPNOTE 6.3: local headers, central directory, end
//! record; no zip64), in pure Rust so the same code builds a SCORM package on the
//! command line and in the browser.
//!
//! Each file is raw-deflated (miniz_oxide) or stored when deflate does not make it
//! smaller. Every entry carries the same date (1980-01-01 00:00, the earliest zip can
//! say), so the same files always give the same bytes. Names are UTF-8 (flag bit 11).

use std::fmt;

use super::crc32::crc32;

/// The most entries and bytes a zip without zip64 records can hold.
const MAX_ENTRIES: usize = 0xFFFF;
/// Version needed to extract: 2.0 (deflate, folders).
const VERSION: u16 = 20;
/// General purpose flag bit 11: the name is UTF-8.
const UTF8_NAMES: u16 = 1 << 11;
/// 1980-01-01 in MS-DOS date format (the time is 00:00:00, 0).
const DOS_DATE: u16 = (1 << 5) | 1;

/// Why a file cannot go into the zip.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ZipError {
    /// A name that is empty, absolute, has `..`, `\` or an empty part, or is too long.
    BadName {
        /// the name given
        name: String,
    },
    /// Two files with the same name.
    Duplicate {
        /// the name given twice
        name: String,
    },
    /// More than 65,535 files or 4 GiB: zip64 is not written.
    TooLarge,
}

impl fmt::Display for ZipError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadName { name } => write!(
                f,
                "'{}' cannot be a file's name in a zip (it must be a relative path with '/' between its parts)",
                name.escape_debug()
            ),
            Self::Duplicate { name } => write!(f, "'{}' is in the zip twice", name.escape_debug()),
            Self::TooLarge => {
                f.write_str("the zip would hold more than 65,535 files or 4 GiB")
            }
        }
    }
}

impl std::error::Error for ZipError {}

/// What the central directory repeats of each entry.
#[derive(Debug)]
struct Entry {
    name: String,
    method: u16,
    crc: u32,
    compressed: u32,
    size: u32,
    offset: u32,
}

/// A zip being written in memory: [`add`](Self::add) files, then [`finish`](Self::finish).
///
/// # Examples
/// ```
/// use chainlab::export::ZipWriter;
/// let mut zip = ZipWriter::new();
/// zip.add("index.html", b"<!doctype html>")?;
/// zip.add("exercises/rr.toml", b"title = \"R-R\"")?;
/// let bytes = zip.finish()?;
/// assert_eq!(&bytes[..4], b"PK\x03\x04");
/// # Ok::<(), chainlab::export::ZipError>(())
/// ```
#[derive(Debug, Default)]
pub struct ZipWriter {
    out: Vec<u8>,
    entries: Vec<Entry>,
}

fn push16(out: &mut Vec<u8>, v: u16) {
    out.extend_from_slice(&v.to_le_bytes());
}

fn push32(out: &mut Vec<u8>, v: u32) {
    out.extend_from_slice(&v.to_le_bytes());
}

/// Whether `n` bytes are more than a zip without zip64 can say (4 GiB).
fn too_many_bytes(n: Option<usize>) -> bool {
    n.is_none_or(|n| u32::try_from(n).is_err())
}

/// Whether `name` is a relative path of non-empty parts, none `.` or `..`.
fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= usize::from(u16::MAX)
        && !name.contains('\\')
        && !name.contains('\0')
        && name
            .split('/')
            .all(|p| !p.is_empty() && p != "." && p != "..")
}

impl ZipWriter {
    /// An empty zip.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The names added so far, in order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.entries.iter().map(|e| e.name.as_str())
    }

    /// Adds a file called `name` (`dir/file.ext`) holding `data`.
    ///
    /// # Errors
    /// [`ZipError::BadName`], [`ZipError::Duplicate`], or [`ZipError::TooLarge`] when the
    /// zip would outgrow what it can say without zip64.
    pub fn add(&mut self, name: &str, data: &[u8]) -> Result<(), ZipError> {
        if !valid_name(name) {
            return Err(ZipError::BadName { name: name.into() });
        }
        if self.entries.iter().any(|e| e.name == name) {
            return Err(ZipError::Duplicate { name: name.into() });
        }
        if self.entries.len() >= MAX_ENTRIES {
            return Err(ZipError::TooLarge);
        }
        let deflated = miniz_oxide::deflate::compress_to_vec(data, 9);
        let (method, body) = if deflated.len() < data.len() {
            (8, deflated.as_slice())
        } else {
            (0, data)
        };
        let too_large = |n: usize| u32::try_from(n).map_err(|_| ZipError::TooLarge);
        let entry = Entry {
            name: name.to_string(),
            method,
            crc: crc32(data),
            compressed: too_large(body.len())?,
            size: too_large(data.len())?,
            offset: too_large(self.out.len())?,
        };
        let end = self
            .out
            .len()
            .checked_add(30 + name.len())
            .and_then(|n| n.checked_add(body.len()));
        if too_many_bytes(end) {
            return Err(ZipError::TooLarge);
        }
        let out = &mut self.out;
        push32(out, 0x0403_4b50);
        push16(out, VERSION);
        push16(out, UTF8_NAMES);
        push16(out, entry.method);
        push16(out, 0);
        push16(out, DOS_DATE);
        push32(out, entry.crc);
        push32(out, entry.compressed);
        push32(out, entry.size);
        #[allow(clippy::cast_possible_truncation)] // checked by valid_name
        push16(out, name.len() as u16);
        push16(out, 0);
        out.extend_from_slice(name.as_bytes());
        out.extend_from_slice(body);
        self.entries.push(entry);
        Ok(())
    }

    /// The zip's bytes: the files, then the central directory and its end record.
    ///
    /// # Errors
    /// [`ZipError::TooLarge`] when the directory would end beyond 4 GiB.
    pub fn finish(self) -> Result<Vec<u8>, ZipError> {
        let Self { mut out, entries } = self;
        let start = out.len();
        for e in &entries {
            push32(&mut out, 0x0201_4b50);
            push16(&mut out, VERSION);
            push16(&mut out, VERSION);
            push16(&mut out, UTF8_NAMES);
            push16(&mut out, e.method);
            push16(&mut out, 0);
            push16(&mut out, DOS_DATE);
            push32(&mut out, e.crc);
            push32(&mut out, e.compressed);
            push32(&mut out, e.size);
            #[allow(clippy::cast_possible_truncation)] // checked by valid_name
            push16(&mut out, e.name.len() as u16);
            push16(&mut out, 0); // extra field
            push16(&mut out, 0); // comment
            push16(&mut out, 0); // disk number
            push16(&mut out, 0); // internal attributes
            push32(&mut out, 0); // external attributes
            push32(&mut out, e.offset);
            out.extend_from_slice(e.name.as_bytes());
        }
        let directory = u32::try_from(out.len() - start).map_err(|_| ZipError::TooLarge)?;
        let start = u32::try_from(start).map_err(|_| ZipError::TooLarge)?;
        // At most MAX_ENTRIES, checked by add.
        let count = u16::try_from(entries.len()).map_err(|_| ZipError::TooLarge)?;
        push32(&mut out, 0x0605_4b50);
        push16(&mut out, 0);
        push16(&mut out, 0);
        push16(&mut out, count);
        push16(&mut out, count);
        push32(&mut out, directory);
        push32(&mut out, start);
        push16(&mut out, 0);
        if too_many_bytes(Some(out.len())) {
            return Err(ZipError::TooLarge);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn u16_at(b: &[u8], i: usize) -> u16 {
        u16::from_le_bytes([b[i], b[i + 1]])
    }

    fn u32_at(b: &[u8], i: usize) -> u32 {
        u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]])
    }

    #[test]
    fn the_end_record_points_at_a_directory_of_every_file() {
        let mut zip = ZipWriter::new();
        let text = "abc ".repeat(100);
        zip.add("a.txt", text.as_bytes()).unwrap();
        zip.add("dir/b.bin", &[1, 2, 3]).unwrap();
        let bytes = zip.finish().unwrap();
        let end = bytes.len() - 22;
        assert_eq!(u32_at(&bytes, end), 0x0605_4b50);
        assert_eq!(u16_at(&bytes, end + 10), 2);
        let dir = u32_at(&bytes, end + 16) as usize;
        assert_eq!(u32_at(&bytes, end + 12) as usize, end - dir);
        // The first directory entry: deflated (smaller), its CRC and sizes, offset 0.
        assert_eq!(u32_at(&bytes, dir), 0x0201_4b50);
        assert_eq!(u16_at(&bytes, dir + 10), 8);
        assert_eq!(u32_at(&bytes, dir + 16), crc32(text.as_bytes()));
        assert_eq!(u32_at(&bytes, dir + 24), 400);
        assert!(u32_at(&bytes, dir + 20) < 400);
        assert_eq!(u32_at(&bytes, dir + 42), 0);
        // Three bytes do not deflate smaller: stored, and readable as they are.
        let local = u32_at(&bytes, dir + 46 + 5 + 42) as usize;
        assert_eq!(u32_at(&bytes, local), 0x0403_4b50);
        assert_eq!(u16_at(&bytes, local + 8), 0);
        assert_eq!(&bytes[local + 30..local + 39], b"dir/b.bin");
        assert_eq!(&bytes[local + 39..local + 42], [1, 2, 3]);
    }

    #[test]
    fn deflated_files_inflate_to_what_was_added() {
        let data: Vec<u8> = (0..5000u32).map(|i| (i % 7) as u8).collect();
        let mut zip = ZipWriter::new();
        zip.add("x", &data).unwrap();
        let bytes = zip.finish().unwrap();
        let size = u32_at(&bytes, 18) as usize;
        let body = &bytes[31..31 + size];
        assert_eq!(miniz_oxide::inflate::decompress_to_vec(body).unwrap(), data);
    }

    #[test]
    fn names_must_be_relative_paths_and_unique() {
        let mut zip = ZipWriter::new();
        for bad in ["", "/etc/passwd", "a/../b", "a//b", "a\\b", "./a", "dir/"] {
            assert_eq!(
                zip.add(bad, b"x"),
                Err(ZipError::BadName { name: bad.into() }),
                "{bad}"
            );
        }
        zip.add("a/b.txt", b"x").unwrap();
        let e = zip.add("a/b.txt", b"y").unwrap_err();
        assert_eq!(e.to_string(), "'a/b.txt' is in the zip twice");
        assert_eq!(zip.names().collect::<Vec<_>>(), ["a/b.txt"]);
    }

    #[test]
    fn the_same_files_give_the_same_bytes() {
        let make = || {
            let mut zip = ZipWriter::new();
            zip.add("a", b"hello hello hello").unwrap();
            zip.finish().unwrap()
        };
        assert_eq!(make(), make());
        assert_eq!(ZipWriter::new().finish().unwrap().len(), 22);
    }
}
