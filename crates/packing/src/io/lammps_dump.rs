//! LAMMPS/LIGGGHTS text dumps: the last frame of `dump custom` with positions (unscaled,
//! unwrapped or scaled) and radius or diameter.

use super::{Packing, bounded_lines, parse_f64};
use crate::PackingError;
use std::io::BufRead;

/// The dump's numbered lines (bounded in length by [`bounded_lines`]).
type Lines<'a> = dyn Iterator<Item = (usize, Result<String, PackingError>)> + 'a;

/// The next numbered line, or `None` at the end.
fn next(lines: &mut Lines<'_>) -> Result<Option<(usize, String)>, PackingError> {
    match lines.next() {
        None => Ok(None),
        Some((n, Ok(l))) => Ok(Some((n, l))),
        Some((_, Err(e))) => Err(e),
    }
}

/// Which frames of a dump to read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frames {
    /// The last (the state a run ended in).
    Last,
    /// The frame at this index, from 0 in file order.
    Index(usize),
    /// Every frame, in file order.
    All,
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
    let mut frames = read_lammps_dump_frames(reader, Frames::Last)?;
    Ok(frames.remove(0).1)
}

/// Reads the chosen frames of a dump, each with its timestep. Only the frames asked for are kept
/// (the last one: one frame's memory).
///
/// # Errors
/// [`PackingError::Parse`] with the line: an item out of order or unknown, a count or timestep
/// that is not an integer, a frame cut short (also the last frame begun but not finished: it is
/// never replaced by the one before), a triclinic box, missing columns; an index beyond the
/// frames; the checks of [`Packing::validate`] on every frame returned.
///
/// ```
/// # use cohesion_packing::io::{read_lammps_dump_frames, Frames};
/// let frame = |t: u32, x: f64| format!("ITEM: TIMESTEP\n{t}\nITEM: NUMBER OF ATOMS\n1\n\
///     ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 {x} 0.5 0.5 0.1\n");
/// let dump = frame(0, 0.2) + &frame(1000, 0.3);
/// let all = read_lammps_dump_frames(dump.as_bytes(), Frames::All).unwrap();
/// assert_eq!((all[0].0, all[1].0), (0, 1000));
/// let first = read_lammps_dump_frames(dump.as_bytes(), Frames::Index(0)).unwrap();
/// assert_eq!(first[0].1.centres[0][0], 0.2);
/// ```
pub fn read_lammps_dump_frames(
    reader: impl BufRead,
    which: Frames,
) -> Result<Vec<(u64, Packing)>, PackingError> {
    let mut lines = bounded_lines(reader);
    let mut kept: Vec<(u64, Packing)> = Vec::new();
    let mut frame_count = 0usize;
    // The line of a frame begun (TIMESTEP) whose ATOMS have not been read yet: a dump cut short
    // there is refused, not silently read as its previous frame.
    let mut open_frame: Option<usize> = None;
    let mut timestep = 0u64;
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
            let (m, v) = next(&mut lines)?.ok_or(PackingError::Parse {
                line: n,
                reason: "missing timestep".into(),
            })?;
            timestep = v.trim().parse().map_err(|_| PackingError::Parse {
                line: m,
                reason: format!("timestep '{}' is not an integer", v.trim()),
            })?;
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
            let b = box_bounds(flags, n, &mut lines)?;
            (box_min, box_max, periodic) = (b.min, b.max, b.periodic);
        } else if let Some(cols) = item.strip_prefix("ATOMS") {
            let count = atoms_expected.ok_or(PackingError::Parse {
                line: n,
                reason: "ATOMS before NUMBER OF ATOMS".into(),
            })?;
            let columns = AtomColumns::from_header(cols, n)?;
            let frame = Packing {
                box_min,
                box_max,
                periodic,
                centres: Vec::new(),
                radii: Vec::new(),
                lines: Vec::new(),
            };
            let p = columns.read_frame(frame, count, n, &mut lines)?;
            match which {
                Frames::Last => kept = vec![(timestep, p)],
                Frames::All => kept.push((timestep, p)),
                Frames::Index(k) if k == frame_count => {
                    kept.push((timestep, p));
                    frame_count += 1;
                    open_frame = None;
                    break;
                }
                Frames::Index(_) => {}
            }
            frame_count += 1;
            open_frame = None;
        } else {
            return Err(PackingError::Parse {
                line: n,
                reason: format!("unknown item '{item}'"),
            });
        }
    }
    if let (Some(line), true) = (open_frame, frame_count > 0) {
        return Err(PackingError::Parse {
            line,
            reason: "the last frame, begun here, ends before its ATOMS (a dump cut short?): refusing to read the previous frame in its place".into(),
        });
    }
    if kept.is_empty() {
        return Err(match which {
            Frames::Index(k) if frame_count > 0 => PackingError::Invalid {
                parameter: "frame",
                reason: format!(
                    "frame {k} asked for, the dump has {frame_count} (frames count from 0)"
                ),
            },
            _ => PackingError::Parse {
                line: 1,
                reason: "no ITEM: ATOMS frame in the dump".into(),
            },
        });
    }
    for (_, p) in &kept {
        p.validate()?;
    }
    Ok(kept)
}

/// An orthogonal box: bounds and periodicity per axis.
struct BoxBounds {
    min: [f64; 3],
    max: [f64; 3],
    periodic: [bool; 3],
}

/// `ITEM: BOX BOUNDS` (orthogonal only), its flags given and its three lines to come.
fn box_bounds(flags: &str, n: usize, lines: &mut Lines<'_>) -> Result<BoxBounds, PackingError> {
    let (mut box_min, mut box_max, mut periodic) = ([0.0; 3], [0.0; 3], [false; 3]);
    let flags: Vec<&str> = flags.split_whitespace().collect();
    if flags.iter().any(|f| ["xy", "xz", "yz"].contains(f)) {
        return Err(PackingError::Parse {
            line: n,
            reason: "triclinic boxes are not supported".into(),
        });
    }
    for a in 0..3 {
        periodic[a] = flags.get(a).is_some_and(|f| *f == "pp");
        let (m, v) = next(lines)?.ok_or(PackingError::Parse {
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
    Ok(BoxBounds {
        min: box_min,
        max: box_max,
        periodic,
    })
}

/// Where the positions and sizes are in an `ITEM: ATOMS` line.
struct AtomColumns<'h> {
    names: Vec<&'h str>,
    position: [usize; 3],
    /// Positions in box fractions (xs ys zs).
    scaled: bool,
    size: usize,
    /// 1 for a radius column, 0.5 for a diameter.
    size_factor: f64,
}

impl<'h> AtomColumns<'h> {
    fn from_header(cols: &'h str, n: usize) -> Result<Self, PackingError> {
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
        } else if let (Some(x), Some(y), Some(z)) = (find(&["xu"]), find(&["yu"]), find(&["zu"])) {
            ([x, y, z], false)
        } else if let (Some(x), Some(y), Some(z)) = (find(&["xs"]), find(&["ys"]), find(&["zs"])) {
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
        Ok(Self {
            names: cols,
            position: pos,
            scaled,
            size: size_col,
            size_factor: factor,
        })
    }

    /// The `count` atom lines of a frame (header at line `n`) into `p`.
    fn read_frame(
        &self,
        mut p: Packing,
        count: usize,
        n: usize,
        lines: &mut Lines<'_>,
    ) -> Result<Packing, PackingError> {
        let (cols, pos, scaled) = (&self.names, self.position, self.scaled);
        let (size_col, factor) = (self.size, self.size_factor);
        let (box_min, box_max) = (p.box_min, p.box_max);
        // The count is only a claim: memory grows with the lines actually read.
        let reserve = count.min(1 << 16);
        p.centres.reserve(reserve);
        p.radii.reserve(reserve);
        p.lines.reserve(reserve);
        for _ in 0..count {
            let (m, v) = next(lines)?.ok_or(PackingError::Parse {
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
        Ok(p)
    }
}
