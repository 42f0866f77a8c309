//! Packing files and LAMMPS/LIGGGHTS text dumps.
//!
//! Packing file: one particle per line `x y z r` (m), `#` comments, and a header line
//! `# box XMIN XMAX YMIN YMAX ZMIN ZMAX periodic|walls`. LAMMPS dumps: the last frame of
//! `ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS / ATOMS ...` blocks, with position columns
//! `x y z`, `xu yu zu` or scaled `xs ys zs`, and `radius` or `diameter`.

use crate::PackingError;
use std::io::{BufRead, Read, Write};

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

/// Reads the last frame of a LAMMPS/LIGGGHTS text dump.
///
/// ```
/// # use cohesion_packing::io::read_lammps_dump;
/// let dump = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n\
///             ITEM: ATOMS id type x y z radius\n1 1 0.25 0.5 0.5 0.1\n2 1 0.75 0.5 0.5 0.1\n";
/// let p = read_lammps_dump(dump.as_bytes()).unwrap();
/// assert_eq!(p.periodic, [true, true, false]);
/// ```
pub fn read_lammps_dump(reader: impl BufRead) -> Result<Packing, PackingError> {
    let mut lines = bounded_lines(reader);
    let mut last: Option<Packing> = None;
    let next = |lines: &mut dyn Iterator<Item = (usize, Result<String, PackingError>)>| -> Result<Option<(usize, String)>, PackingError> {
        match lines.next() {
            None => Ok(None),
            Some((n, Ok(l))) => Ok(Some((n, l))),
            Some((_, Err(e))) => Err(e),
        }
    };
    // The line of a frame begun (TIMESTEP) whose ATOMS have not been read yet: a dump cut short
    // there is refused, not silently read as its previous frame.
    let mut open_frame: Option<usize> = None;
    let mut atoms_expected: Option<usize> = None;
    let mut box_min = [0.0; 3];
    let mut box_max = [0.0; 3];
    let mut periodic = [false; 3];
    while let Some((n, line)) = next(&mut lines)? {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        let Some(item) = t.strip_prefix("ITEM:") else {
            return Err(PackingError::Parse {
                line: n,
                reason: format!("expected an 'ITEM:' line, found '{t}'"),
            });
        };
        let item = item.trim();
        if item.starts_with("TIMESTEP") {
            open_frame = Some(n);
            next(&mut lines)?;
        } else if item.starts_with("NUMBER OF ATOMS") {
            let (m, v) = next(&mut lines)?.ok_or(PackingError::Parse {
                line: n,
                reason: "missing atom count".into(),
            })?;
            atoms_expected = Some(v.trim().parse().map_err(|_| PackingError::Parse {
                line: m,
                reason: format!("atom count '{}' is not an integer", v.trim()),
            })?);
        } else if let Some(flags) = item.strip_prefix("BOX BOUNDS") {
            let flags: Vec<&str> = flags.split_whitespace().collect();
            if flags.iter().any(|f| ["xy", "xz", "yz"].contains(f)) {
                return Err(PackingError::Parse {
                    line: n,
                    reason: "triclinic boxes are not supported".into(),
                });
            }
            for a in 0..3 {
                periodic[a] = flags.get(a).is_some_and(|f| *f == "pp");
                let (m, v) = next(&mut lines)?.ok_or(PackingError::Parse {
                    line: n,
                    reason: "missing box bounds".into(),
                })?;
                let f: Vec<&str> = v.split_whitespace().collect();
                if f.len() < 2 {
                    return Err(PackingError::Parse {
                        line: m,
                        reason: "box bounds need 'lo hi'".into(),
                    });
                }
                box_min[a] = parse_f64(f[0], m, "box bound")?;
                box_max[a] = parse_f64(f[1], m, "box bound")?;
            }
        } else if let Some(cols) = item.strip_prefix("ATOMS") {
            let cols: Vec<&str> = cols.split_whitespace().collect();
            let find = |names: &[&str]| {
                names
                    .iter()
                    .find_map(|nm| cols.iter().position(|c| c == nm))
            };
            let (pos, scaled) = if let (Some(x), Some(y), Some(z)) =
                (find(&["x"]), find(&["y"]), find(&["z"]))
            {
                ([x, y, z], false)
            } else if let (Some(x), Some(y), Some(z)) =
                (find(&["xu"]), find(&["yu"]), find(&["zu"]))
            {
                ([x, y, z], false)
            } else if let (Some(x), Some(y), Some(z)) =
                (find(&["xs"]), find(&["ys"]), find(&["zs"]))
            {
                ([x, y, z], true)
            } else {
                return Err(PackingError::Parse {
                    line: n,
                    reason: format!("ATOMS columns {cols:?} have no x y z (or xu yu zu, xs ys zs)"),
                });
            };
            let (size_col, factor) = match (find(&["radius"]), find(&["diameter"])) {
                (Some(c), _) => (c, 1.0),
                (None, Some(c)) => (c, 0.5),
                _ => {
                    return Err(PackingError::Parse {
                        line: n,
                        reason: format!("ATOMS columns {cols:?} have no radius or diameter"),
                    });
                }
            };
            let count = atoms_expected.ok_or(PackingError::Parse {
                line: n,
                reason: "ATOMS before NUMBER OF ATOMS".into(),
            })?;
            // The count is only a claim: memory grows with the lines actually read.
            let reserve = count.min(1 << 16);
            let mut p = Packing {
                box_min,
                box_max,
                periodic,
                centres: Vec::with_capacity(reserve),
                radii: Vec::with_capacity(reserve),
                lines: Vec::with_capacity(reserve),
            };
            for _ in 0..count {
                let (m, v) = next(&mut lines)?.ok_or(PackingError::Parse {
                    line: n,
                    reason: format!("the frame ends before its {count} atoms"),
                })?;
                let f: Vec<&str> = v.split_whitespace().collect();
                if f.len() < cols.len() {
                    return Err(PackingError::Parse {
                        line: m,
                        reason: format!(
                            "{} fields where the ATOMS header names {}",
                            f.len(),
                            cols.len()
                        ),
                    });
                }
                let mut c = [0.0; 3];
                for a in 0..3 {
                    let v = parse_f64(f[pos[a]], m, cols[pos[a]])?;
                    c[a] = if scaled {
                        box_min[a] + v * (box_max[a] - box_min[a])
                    } else {
                        v
                    };
                }
                p.centres.push(c);
                p.radii
                    .push(factor * parse_f64(f[size_col], m, cols[size_col])?);
                p.lines.push(m);
            }
            last = Some(p);
            open_frame = None;
        } else {
            return Err(PackingError::Parse {
                line: n,
                reason: format!("unknown item '{item}'"),
            });
        }
    }
    if let (Some(line), Some(_)) = (open_frame, &last) {
        return Err(PackingError::Parse {
            line,
            reason: "the last frame, begun here, ends before its ATOMS (a dump cut short?): refusing to read the previous frame in its place".into(),
        });
    }
    let p = last.ok_or(PackingError::Parse {
        line: 1,
        reason: "no ITEM: ATOMS frame in the dump".into(),
    })?;
    p.validate()?;
    Ok(p)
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
