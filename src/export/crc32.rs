//! CRC-32 (IEEE 802.3, the polynomial of zip, gzip and PNG), for the zip writer.

/// The reflected polynomial 0x04C11DB7.
const POLYNOMIAL: u32 = 0xEDB8_8320;

/// The remainder of each byte, computed once at compile time.
const TABLE: [u32; 256] = {
    let mut table = [0u32; 256];
    let mut n = 0;
    while n < 256 {
        #[allow(clippy::cast_possible_truncation)] // n < 256
        let mut c = n as u32;
        let mut k = 0;
        while k < 8 {
            c = if c & 1 == 1 {
                POLYNOMIAL ^ (c >> 1)
            } else {
                c >> 1
            };
            k += 1;
        }
        table[n] = c;
        n += 1;
    }
    table
};

/// The CRC-32 of `bytes`, as zip stores it.
///
/// # Examples
/// ```
/// use chainlab::export::crc32;
/// assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
/// ```
#[must_use]
pub fn crc32(bytes: &[u8]) -> u32 {
    !bytes
        .iter()
        .fold(!0u32, |c, &b| TABLE[usize::from((c as u8) ^ b)] ^ (c >> 8))
}

#[cfg(test)]
mod tests {
    use super::crc32;

    #[test]
    fn crc32_gives_the_published_check_values() {
        // The check value of the CRC catalogue, and values zlib's crc32 gives.
        let fox = b"The quick brown fox jumps over the lazy dog";
        for (bytes, check) in [
            (&b""[..], 0),
            (b"123456789", 0xCBF4_3926),
            (b"a", 0xE8B7_BE43),
            (fox, 0x414F_A339),
            (&[0u8; 32], 0x190A_55AD),
            (&[0xFFu8; 32], 0xFF6C_AB0B),
        ] {
            assert_eq!(crc32(bytes), check, "{bytes:?}");
        }
    }
}
