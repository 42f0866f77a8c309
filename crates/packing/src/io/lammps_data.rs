//! LAMMPS/LIGGGHTS data files (`read_data`) of spheres, `atom_style sphere`, SI units: the start
//! of a DEM run from a packing, and a packing read back from one.
//!
//! The Atoms section of `atom_style sphere` has the columns `atom-ID atom-type diameter density
//! x y z`, optionally followed by the image flags `ix iy iz`. A data file does not record its
//! boundaries: it is read as periodic (as `cohesion pack` writes it) unless its title line, the
//! first, says `walls`.

use super::{Packing, bounded_lines, parse_f64};
use crate::PackingError;
use std::io::{BufRead, Write};

/// Writes `p` as a data file, every sphere of type 1 with density `density_kg_m3`.
///
/// # Errors
/// The writer's.
pub fn write_lammps_data(
    mut w: impl Write,
    p: &Packing,
    density_kg_m3: f64,
) -> std::io::Result<()> {
    let boundary = if p.periodic.iter().all(|&b| b) {
        "periodic"
    } else {
        "walls"
    };
    writeln!(
        w,
        "cohesion packing: {} spheres in a {boundary} box (LAMMPS atom_style sphere, units si)\n",
        p.radii.len()
    )?;
    writeln!(w, "{} atoms\n1 atom types\n", p.radii.len())?;
    for (a, name) in ["x", "y", "z"].iter().enumerate() {
        writeln!(w, "{:?} {:?} {name}lo {name}hi", p.box_min[a], p.box_max[a])?;
    }
    writeln!(w, "\nAtoms # sphere\n")?;
    for (i, (c, r)) in p.centres.iter().zip(&p.radii).enumerate() {
        writeln!(
            w,
            "{} 1 {:?} {density_kg_m3:?} {:?} {:?} {:?}",
            i + 1,
            2.0 * r,
            c[0],
            c[1],
            c[2]
        )?;
    }
    Ok(())
}

fn parse_error(line: usize, reason: impl Into<String>) -> PackingError {
    PackingError::Parse {
        line,
        reason: reason.into(),
    }
}

/// What the header has said so far.
#[derive(Default)]
struct Header {
    atoms: Option<(usize, usize)>,
    bounds: [Option<(f64, f64)>; 3],
}

impl Header {
    /// Reads one header line (`N atoms`, `lo hi xlo xhi`, ...); other header keywords are
    /// skipped; a tilted (triclinic) box is refused.
    fn line(&mut self, n: usize, t: &str) -> Result<(), PackingError> {
        let f: Vec<&str> = t.split_whitespace().collect();
        match f.as_slice() {
            [count, "atoms"] => {
                let c = count
                    .parse()
                    .map_err(|_| parse_error(n, format!("atom count '{count}' is not a count")))?;
                self.atoms = Some((c, n));
            }
            [lo, hi, name, _] if ["xlo", "ylo", "zlo"].contains(name) => {
                let a = ["xlo", "ylo", "zlo"]
                    .iter()
                    .position(|x| x == name)
                    .unwrap_or(0);
                self.bounds[a] = Some((
                    parse_f64(lo, n, "box bound")?,
                    parse_f64(hi, n, "box bound")?,
                ));
            }
            [_, _, _, "xy", "xz", "yz"] => {
                return Err(parse_error(n, "a tilted (triclinic) box is not supported"));
            }
            _ => {}
        }
        Ok(())
    }
}

/// The first word of a section header line, if it is one of the data file's sections.
fn section_name(t: &str) -> Option<&str> {
    let name = t.split('#').next().unwrap_or("").trim();
    const SECTIONS: [&str; 8] = [
        "Atoms",
        "Velocities",
        "Masses",
        "Bonds",
        "Angles",
        "Dihedrals",
        "Impropers",
        "Ellipsoids",
    ];
    SECTIONS.contains(&name).then_some(name)
}

/// Reads the spheres of a data file of `atom_style sphere`.
///
/// # Errors
/// [`PackingError::Parse`] with the line: a missing atom count, box bound or Atoms section, an
/// Atoms section of another style or with too few or too many rows, a cell that is not a finite
/// number, a diameter ≤ 0, a tilted box; and the checks of [`Packing::validate`].
///
/// ```
/// # use cohesion_packing::io::read_lammps_data;
/// let text = "title\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\n\
///             Atoms # sphere\n\n1 1 0.2 2500 0.25 0.5 0.5\n2 1 0.2 2500 0.75 0.5 0.5\n";
/// let p = read_lammps_data(text.as_bytes()).unwrap();
/// assert_eq!(p.radii, vec![0.1, 0.1]);
/// assert_eq!(p.periodic, [true; 3]);
/// ```
pub fn read_lammps_data(reader: impl BufRead) -> Result<Packing, PackingError> {
    let mut lines = bounded_lines(reader);
    let title = match lines.next() {
        Some((_, l)) => l?,
        None => {
            return Err(parse_error(
                1,
                "empty file: a data file starts with a title line",
            ));
        }
    };
    let mut header = Header::default();
    let mut section: Option<(String, usize)> = None;
    let mut p = Packing {
        box_min: [0.0; 3],
        box_max: [0.0; 3],
        periodic: [!title.contains("walls"); 3],
        centres: Vec::new(),
        radii: Vec::new(),
        lines: Vec::new(),
    };
    let mut atoms_seen = false;
    for (n, line) in lines {
        let line = line?;
        let t = line.split('#').next().unwrap_or("").trim();
        if let Some(name) = section_name(line.trim()) {
            if name == "Atoms" {
                let style = line.split('#').nth(1).map(str::trim).unwrap_or("sphere");
                if style != "sphere" {
                    return Err(parse_error(
                        n,
                        format!(
                            "Atoms of atom_style '{style}': only atom_style sphere (id type diameter density x y z) is read"
                        ),
                    ));
                }
                atoms_seen = true;
            }
            section = Some((name.to_owned(), n));
            continue;
        }
        if t.is_empty() {
            continue;
        }
        match &section {
            None => header.line(n, t)?,
            Some((name, _)) if name == "Atoms" => atom_row(&mut p, n, t, header.atoms)?,
            Some(_) => {}
        }
    }
    let Some((count, count_line)) = header.atoms else {
        return Err(parse_error(2, "no 'N atoms' line in the header"));
    };
    if !atoms_seen {
        return Err(parse_error(count_line, "no Atoms section"));
    }
    if p.radii.len() != count {
        return Err(parse_error(
            count_line,
            format!(
                "the header says {count} atoms, the Atoms section has {}",
                p.radii.len()
            ),
        ));
    }
    for a in 0..3 {
        let (lo, hi) = header.bounds[a].ok_or_else(|| {
            parse_error(
                2,
                format!(
                    "no '{} {}' box bounds",
                    ["xlo", "ylo", "zlo"][a],
                    ["xhi", "yhi", "zhi"][a]
                ),
            )
        })?;
        p.box_min[a] = lo;
        p.box_max[a] = hi;
    }
    p.validate()?;
    Ok(p)
}

/// One row of the Atoms section: id type diameter density x y z [ix iy iz].
fn atom_row(
    p: &mut Packing,
    n: usize,
    t: &str,
    atoms: Option<(usize, usize)>,
) -> Result<(), PackingError> {
    let f: Vec<&str> = t.split_whitespace().collect();
    if f.len() != 7 && f.len() != 10 {
        return Err(parse_error(
            n,
            format!(
                "{} columns: atom_style sphere has 7 (id type diameter density x y z) or 10 (with image flags)",
                f.len()
            ),
        ));
    }
    if atoms.is_some_and(|(count, _)| p.radii.len() >= count) {
        return Err(parse_error(
            n,
            "more Atoms rows than the header's atom count",
        ));
    }
    let d = parse_f64(f[2], n, "diameter")?;
    if !(d > 0.0) {
        return Err(parse_error(n, format!("diameter {d} must be > 0")));
    }
    parse_f64(f[3], n, "density")?;
    p.centres.push([
        parse_f64(f[4], n, "x")?,
        parse_f64(f[5], n, "y")?,
        parse_f64(f[6], n, "z")?,
    ]);
    p.radii.push(0.5 * d);
    p.lines.push(n);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn packing() -> Packing {
        Packing {
            box_min: [0.0, -1e-4, 0.0],
            box_max: [2e-4, 1e-4, 3e-4],
            periodic: [true; 3],
            centres: vec![[1e-5, 0.0, 1e-4], [1.3e-4, 5e-5, 2.9e-4]],
            radii: vec![1e-5, 2.25e-5],
            lines: vec![],
        }
    }

    #[test]
    fn a_written_data_file_reads_back_bit_for_bit() {
        let p = packing();
        let mut out = Vec::new();
        write_lammps_data(&mut out, &p, 2500.0).unwrap();
        let q = read_lammps_data(out.as_slice()).unwrap();
        assert_eq!(
            (q.box_min, q.box_max, q.periodic),
            (p.box_min, p.box_max, p.periodic)
        );
        assert_eq!((q.centres, q.radii), (p.centres, p.radii));
    }

    #[test]
    fn the_mistakes_of_a_data_file_are_named_with_their_line() {
        let mut out = Vec::new();
        write_lammps_data(&mut out, &packing(), 2500.0).unwrap();
        let good = String::from_utf8(out).unwrap();
        let cases = [
            (
                good.replace("2 atoms", "3 atoms"),
                "the header says 3 atoms",
            ),
            (
                good.replace("Atoms # sphere", "Atoms # atomic"),
                "atom_style 'atomic'",
            ),
            (good.replace(" 2500.0 ", " x "), "density 'x'"),
            (good.replace("1 1 2e-5", "1 1 -2e-5"), "must be > 0"),
            (
                good.replace("0.0 0.0003 zlo zhi\n", ""),
                "no 'zlo zhi' box bounds",
            ),
            (
                good.replace("Atoms # sphere", "Velocities"),
                "no Atoms section",
            ),
            (format!("{good}3 1 1e-5 2500 0 0 0 0\n"), "8 columns"),
            (
                good.replace("0.0 0.0003 zlo zhi", "0.0 0.0003 zlo zhi\n0 0 0 xy xz yz"),
                "triclinic",
            ),
        ];
        for (text, expected) in cases {
            let e = read_lammps_data(text.as_bytes()).unwrap_err().to_string();
            assert!(e.contains(expected), "{expected}: {e}");
        }
        let walls = good.replace("periodic box", "walls box");
        assert_eq!(
            read_lammps_data(walls.as_bytes()).unwrap().periodic,
            [false; 3]
        );
    }
}
