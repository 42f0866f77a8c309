//! Packing files and LAMMPS/LIGGGHTS text dumps.
//!
//! Packing file: one particle per line `x y z r` (m), `#` comments, and a header line
//! `# box XMIN XMAX YMIN YMAX ZMIN ZMAX periodic|walls`. LAMMPS dumps: the last frame of
//! `ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS / ATOMS ...` blocks, with position columns
//! `x y z`, `xu yu zu` or scaled `xs ys zs`, and `radius` or `diameter`.

use crate::PackingError;
use std::io::{BufRead, Read, Write};

mod lammps_data;
mod lammps_dump;

pub use lammps_data::{read_lammps_data, write_lammps_data};
pub use lammps_dump::{Frames, read_lammps_dump, read_lammps_dump_frames};

/// The longest line a packing file or dump may have (1 MiB; a sphere's line is under 200
/// bytes): an input without line breaks is refused at the limit instead of filling memory.
pub const MAX_LINE_BYTES: u64 = 1 << 20;

/// Lines of `reader`, numbered from 1, each at most [`MAX_LINE_BYTES`].
fn bounded_lines(
    mut reader: impl BufRead,
) -> impl Iterator<Item = (usize, Result<String, PackingError>)> {
    let mut n = 0;
    std::iter::from_fn(move || {
        n += 1;
        let mut buf = Vec::new();
        match (&mut reader)
            .take(MAX_LINE_BYTES + 1)
            .read_until(b'\n', &mut buf)
        {
            Ok(0) => None,
            Ok(_) if buf.len() as u64 > MAX_LINE_BYTES => Some((
                n,
                Err(PackingError::Parse {
                    line: n,
                    reason: format!("longer than {MAX_LINE_BYTES} bytes (the limit of a line)"),
                }),
            )),
            Ok(_) => {
                while buf.last().is_some_and(|b| *b == b'\n' || *b == b'\r') {
                    buf.pop();
                }
                Some((
                    n,
                    String::from_utf8(buf).map_err(|_| PackingError::Parse {
                        line: n,
                        reason: "not valid UTF-8 text".into(),
                    }),
                ))
            }
            Err(e) => Some((
                n,
                Err(PackingError::Parse {
                    line: n,
                    reason: format!("read error: {e}"),
                }),
            )),
        }
    })
}

/// A packing: a box and its spheres.
#[derive(Debug, Clone, PartialEq)]
pub struct Packing {
    /// Lower box corner (m).
    pub box_min: [f64; 3],
    /// Upper box corner (m).
    pub box_max: [f64; 3],
    /// Periodic along each axis (else walls).
    pub periodic: [bool; 3],
    /// Sphere centres (m).
    pub centres: Vec<[f64; 3]>,
    /// Sphere radii (m).
    pub radii: Vec<f64>,
    /// Input line of each sphere (for error messages).
    pub lines: Vec<usize>,
}

impl Packing {
    /// Box edge lengths (m).
    pub fn lengths_m(&self) -> [f64; 3] {
        [0, 1, 2].map(|a| self.box_max[a] - self.box_min[a])
    }

    /// Checks the box and every sphere.
    pub fn validate(&self) -> Result<(), PackingError> {
        for a in 0..3 {
            let (lo, hi) = (self.box_min[a], self.box_max[a]);
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return Err(PackingError::Invalid {
                    parameter: "box",
                    reason: format!("axis {a}: bounds [{lo}, {hi}] must be finite with max > min"),
                });
            }
        }
        let lengths = self.lengths_m();
        let volume = lengths[0] * lengths[1] * lengths[2];
        if !(lengths.iter().all(|l| l.is_finite()) && volume.is_finite() && volume.is_normal()) {
            return Err(PackingError::Invalid {
                parameter: "box",
                reason: format!(
                    "edge lengths {lengths:?} m give a volume of {volume:e} m3: it must be finite and positive"
                ),
            });
        }
        for (i, (c, r)) in self.centres.iter().zip(&self.radii).enumerate() {
            let line = self.lines.get(i).copied().unwrap_or(0);
            if !(r.is_finite() && *r > 0.0) || c.iter().any(|v| !v.is_finite()) {
                return Err(PackingError::Parse {
                    line,
                    reason: "position and radius must be finite, radius > 0".into(),
                });
            }
            let inside = |a: usize| {
                let slack = 1e-9 * lengths[a];
                c[a] >= self.box_min[a] - slack && c[a] <= self.box_max[a] + slack
            };
            if let Some(a) = (0..3).find(|&a| !self.periodic[a] && !inside(a)) {
                return Err(PackingError::Parse {
                    line,
                    reason: format!(
                        "sphere centre {:?} is outside the walled box along axis {a} ([{}, {}])",
                        c, self.box_min[a], self.box_max[a]
                    ),
                });
            }
            if (0..3).any(|a| 2.0 * r > lengths[a]) {
                return Err(PackingError::Parse {
                    line,
                    reason: format!("sphere of diameter {} m is larger than the box", 2.0 * r),
                });
            }
        }
        Ok(())
    }
}

fn parse_f64(s: &str, line: usize, what: &str) -> Result<f64, PackingError> {
    s.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| PackingError::Parse {
            line,
            reason: format!("{what} '{s}' is not a finite number"),
        })
}

/// Reads a packing text file.
///
/// ```
/// # use cohesion_packing::io::read_packing;
/// let text = "# box 0 1 0 1 0 1 periodic\n0.25 0.5 0.5 0.1\n0.75 0.5 0.5 0.1\n";
/// let p = read_packing(text.as_bytes()).unwrap();
/// assert_eq!(p.radii.len(), 2);
/// assert_eq!(p.periodic, [true; 3]);
/// ```
pub fn read_packing(reader: impl BufRead) -> Result<Packing, PackingError> {
    let mut packing = Packing {
        box_min: [0.0; 3],
        box_max: [0.0; 3],
        periodic: [false; 3],
        centres: Vec::new(),
        radii: Vec::new(),
        lines: Vec::new(),
    };
    let mut box_line: Option<usize> = None;
    for (n, line) in bounded_lines(reader) {
        let line = line?;
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        if let Some(comment) = t.strip_prefix('#') {
            let f: Vec<&str> = comment.split_whitespace().collect();
            if f.first() == Some(&"box") {
                if let Some(first) = box_line {
                    return Err(PackingError::Parse {
                        line: n,
                        reason: format!("a second box header (the first is on line {first})"),
                    });
                }
                if f.len() != 8 {
                    return Err(PackingError::Parse { line: n, reason: "box header must be '# box XMIN XMAX YMIN YMAX ZMIN ZMAX periodic|walls'".into() });
                }
                for a in 0..3 {
                    packing.box_min[a] = parse_f64(f[1 + 2 * a], n, "box bound")?;
                    packing.box_max[a] = parse_f64(f[2 + 2 * a], n, "box bound")?;
                }
                packing.periodic = match f[7] {
                    "periodic" => [true; 3],
                    "walls" => [false; 3],
                    other => {
                        return Err(PackingError::Parse {
                            line: n,
                            reason: format!("boundary '{other}' must be periodic or walls"),
                        });
                    }
                };
                box_line = Some(n);
            }
            continue;
        }
        let f: Vec<&str> = t.split_whitespace().collect();
        if f.len() != 4 {
            return Err(PackingError::Parse {
                line: n,
                reason: format!("expected 4 fields 'x y z r', found {}", f.len()),
            });
        }
        packing.centres.push([
            parse_f64(f[0], n, "x")?,
            parse_f64(f[1], n, "y")?,
            parse_f64(f[2], n, "z")?,
        ]);
        packing.radii.push(parse_f64(f[3], n, "r")?);
        packing.lines.push(n);
    }
    if box_line.is_none() {
        return Err(PackingError::Parse {
            line: 1,
            reason: "missing '# box XMIN XMAX YMIN YMAX ZMIN ZMAX periodic|walls' header".into(),
        });
    }
    packing.validate()?;
    Ok(packing)
}

/// Writes a packing text file (positions and radii with full precision).
pub fn write_packing(mut w: impl Write, p: &Packing) -> std::io::Result<()> {
    let boundary = if p.periodic.iter().all(|&b| b) {
        "periodic"
    } else {
        "walls"
    };
    writeln!(w, "# cohesion packing: {} spheres", p.radii.len())?;
    writeln!(
        w,
        "# box {:?} {:?} {:?} {:?} {:?} {:?} {boundary}",
        p.box_min[0], p.box_max[0], p.box_min[1], p.box_max[1], p.box_min[2], p.box_max[2]
    )?;
    for (c, r) in p.centres.iter().zip(&p.radii) {
        writeln!(w, "{:?} {:?} {:?} {:?}", c[0], c[1], c[2], r)?;
    }
    Ok(())
}

#[cfg(test)]
mod hostile_input_tests {
    use super::*;

    fn dump_error(text: &str) -> String {
        read_lammps_dump(text.as_bytes()).unwrap_err().to_string()
    }

    #[test]
    fn an_absurd_atom_count_is_bounded_by_the_lines_the_file_holds() {
        for count in ["1000000000000000000", "1000000000"] {
            let dump = format!(
                "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{count}\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n"
            );
            let e = dump_error(&dump);
            assert!(e.contains("line 9") && e.contains("ends before its"), "{e}");
        }
    }

    #[test]
    fn a_dump_cut_in_its_last_frame_is_refused_not_read_as_the_frame_before() {
        let frame = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n";
        let cut = format!("{frame}ITEM: TIMESTEP\n5\n");
        let e = dump_error(&cut);
        assert!(e.contains("line 11") && e.contains("cut short"), "{e}");
        assert!(read_lammps_dump(frame.as_bytes()).is_ok());
    }

    #[test]
    fn walled_boxes_hold_their_spheres_and_have_one_box() {
        let outside = "# box 0 1 0 1 0 1 walls\n0.5 0.5 0.5 0.1\n3 0.5 0.5 0.1\n";
        let e = read_packing(outside.as_bytes()).unwrap_err().to_string();
        assert!(
            e.contains("line 3") && e.contains("outside the walled box"),
            "{e}"
        );
        // Periodic boxes may hold unwrapped centres.
        let periodic = outside.replace("walls", "periodic");
        assert!(read_packing(periodic.as_bytes()).is_ok());
        let two = "# box 0 1 0 1 0 1 walls\n# box 0 2 0 2 0 2 walls\n0.5 0.5 0.5 0.1\n";
        let e = read_packing(two.as_bytes()).unwrap_err().to_string();
        assert!(
            e.contains("line 2") && e.contains("second box header"),
            "{e}"
        );
        let infinite = "# box 0 1e308 0 1e308 0 1e308 periodic\n0.5 0.5 0.5 0.1\n";
        let e = read_packing(infinite.as_bytes()).unwrap_err().to_string();
        assert!(e.contains("volume"), "{e}");
    }

    #[test]
    fn an_endless_line_is_refused_at_the_limit() {
        let zeros = std::io::BufReader::new(std::io::repeat(b'0').take(3 * MAX_LINE_BYTES));
        let e = read_packing(zeros).unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("longer than"), "{e}");
        let zeros = std::io::BufReader::new(std::io::repeat(0).take(3 * MAX_LINE_BYTES));
        assert!(read_lammps_dump(zeros).is_err());
    }
}
