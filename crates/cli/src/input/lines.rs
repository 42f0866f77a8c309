//! Physical lines of a text input, numbered as an editor numbers them.
//!
//! A line ends at `\n`, `\r\n` or a lone `\r` (old Mac exports), so line numbers in messages are
//! right for every common line ending. A line longer than [`MAX_LINE_BYTES`] is refused before
//! it is held in memory, so an endless input without line breaks (`/dev/zero`) is an error, not
//! an exhausted machine.

use crate::error::CliError;
use std::io::BufRead;

/// The longest line any reader accepts (1 MiB): far beyond any row of numbers.
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// Reads physical lines from a buffered reader, keeping the 1-based number of the last one.
pub struct Lines<R> {
    reader: R,
    number: u64,
    /// The previous line ended with `\r`: a `\n` at the start of the next read belongs to it.
    after_cr: bool,
    what: String,
}

impl<R: BufRead> Lines<R> {
    /// Lines of `reader`; `what` names the input in errors (`--input points.csv`).
    pub fn new(reader: R, what: impl Into<String>) -> Self {
        Self {
            reader,
            number: 0,
            after_cr: false,
            what: what.into(),
        }
    }

    /// The number of the line last returned (0 before the first).
    pub fn number(&self) -> u64 {
        self.number
    }

    /// Reads the next line into `buf` (cleared first, without its line ending); `false` at the
    /// end of the input.
    pub fn next_into(&mut self, buf: &mut Vec<u8>) -> Result<bool, CliError> {
        buf.clear();
        let mut any = false;
        loop {
            let chunk = match self.reader.fill_buf() {
                Ok(c) => c,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(CliError::io(&self.what, e)),
            };
            if chunk.is_empty() {
                if any {
                    self.number += 1;
                }
                return Ok(any);
            }
            let mut start = 0;
            if self.after_cr {
                self.after_cr = false;
                if chunk[0] == b'\n' {
                    start = 1;
                }
            }
            let rest = &chunk[start..];
            match rest.iter().position(|&b| b == b'\n' || b == b'\r') {
                Some(end) => {
                    push(buf, &rest[..end], &self.what, self.number)?;
                    self.after_cr = rest[end] == b'\r';
                    self.reader.consume(start + end + 1);
                    self.number += 1;
                    return Ok(true);
                }
                None => {
                    let n = rest.len();
                    push(buf, rest, &self.what, self.number)?;
                    any |= n > 0;
                    self.reader.consume(start + n);
                }
            }
        }
    }
}

/// Appends `bytes` to the line in `buf` unless the line would exceed [`MAX_LINE_BYTES`].
fn push(buf: &mut Vec<u8>, bytes: &[u8], what: &str, before: u64) -> Result<(), CliError> {
    if buf.len() + bytes.len() > MAX_LINE_BYTES {
        return Err(CliError::input(format!(
            "{what}: line {}: longer than {MAX_LINE_BYTES} bytes (the limit of a line in any input)",
            before + 1
        )));
    }
    buf.extend_from_slice(bytes);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(bytes: &[u8], capacity: usize) -> Vec<(u64, String)> {
        let reader = std::io::BufReader::with_capacity(capacity, bytes);
        let mut l = Lines::new(reader, "test");
        let mut buf = Vec::new();
        let mut out = Vec::new();
        while l.next_into(&mut buf).unwrap() {
            out.push((l.number(), String::from_utf8(buf.clone()).unwrap()));
        }
        out
    }

    #[test]
    fn every_line_ending_numbers_lines_alike() {
        let want: Vec<(u64, String)> = vec![(1, "a".into()), (2, String::new()), (3, "b,c".into())];
        // Buffer sizes down to one byte split a CRLF across reads.
        for cap in [1, 2, 3, 64] {
            assert_eq!(lines(b"a\n\nb,c\n", cap), want);
            assert_eq!(lines(b"a\r\n\r\nb,c\r\n", cap), want);
            assert_eq!(lines(b"a\r\rb,c\r", cap), want);
            assert_eq!(lines(b"a\n\nb,c", cap), want, "no final line break");
        }
    }

    #[test]
    fn an_endless_line_is_refused_at_the_limit() {
        let zeros = std::io::repeat(0).take(3 * MAX_LINE_BYTES as u64);
        use std::io::Read;
        let mut l = Lines::new(std::io::BufReader::new(zeros), "--input /dev/zero");
        let mut buf = Vec::new();
        let e = l.next_into(&mut buf).unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("longer than"), "{e}");
        assert!(buf.len() <= MAX_LINE_BYTES);
    }
}
