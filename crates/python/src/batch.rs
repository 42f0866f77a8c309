//! What every vectorised call shares: input columns that broadcast (one value or one per
//! element), the parallel evaluation that keeps input order and reports the first bad element,
//! and the unit-slip warnings of a column.

use cohesion_forces::plausible::Quantity;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;

/// Elements evaluated by one task: large enough that task hand-offs cost nothing next to the
/// work, small enough that two threads share a 10⁴-element call.
const CHUNK: usize = 1024;

/// One input column after broadcasting: a single value for every element, or one per element.
#[derive(Debug, Clone, Copy)]
pub struct Column<'a> {
    /// The parameter name, as the command line's column (`volume_m3`).
    pub name: &'static str,
    values: &'a [f64],
}

impl<'a> Column<'a> {
    /// A column of `values` (length 1 or the element count, checked by [`Shape::check`]).
    pub fn new(name: &'static str, values: &'a [f64]) -> Self {
        Self { name, values }
    }

    /// The value of element `i`.
    #[inline]
    pub fn at(&self, i: usize) -> f64 {
        if self.values.len() == 1 {
            self.values[0]
        } else {
            self.values[i]
        }
    }

    /// The value of element `i` of an optional column, NaN meaning "not given".
    #[inline]
    pub fn given_at(column: Option<&Self>, i: usize) -> Option<f64> {
        column.map(|c| c.at(i)).filter(|v| !v.is_nan())
    }
}

/// The contiguous values of a 1-D float64 array (the Python layer makes every column one).
pub fn values<'a>(name: &str, a: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|e| PyValueError::new_err(format!("{name}: not a contiguous array ({e})")))
}

/// An optional column: absent (None), or its values.
pub fn optional<'a>(
    name: &'static str,
    a: &'a Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<Option<Column<'a>>> {
    a.as_ref()
        .map(|a| values(name, a).map(|v| Column::new(name, v)))
        .transpose()
}

/// The broadcast shape of a call: how elements are indexed in messages.
#[derive(Debug, Clone)]
pub struct Shape {
    /// The function, for messages (`capillary_force`).
    pub function: &'static str,
    /// The shape of the broadcast inputs (empty for scalars).
    pub dims: Vec<usize>,
}

impl Shape {
    /// The element count.
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Refuses a column of neither 1 nor [`Shape::len`] values.
    pub fn check(&self, columns: &[&Column<'_>]) -> PyResult<()> {
        let n = self.len();
        for c in columns {
            if c.values.len() != 1 && c.values.len() != n {
                return Err(PyValueError::new_err(format!(
                    "{}: {} has {} values for {n} elements",
                    self.function,
                    c.name,
                    c.values.len()
                )));
            }
        }
        Ok(())
    }

    /// Element `i` as a user indexes it: `3`, or `(1, 2)` for a 2-D call.
    pub fn index(&self, mut i: usize) -> String {
        if self.dims.len() <= 1 {
            return i.to_string();
        }
        let mut at = vec![0; self.dims.len()];
        for (slot, &d) in at.iter_mut().zip(&self.dims).rev() {
            *slot = i % d.max(1);
            i /= d.max(1);
        }
        let parts: Vec<String> = at.iter().map(usize::to_string).collect();
        format!("({})", parts.join(", "))
    }

    /// "element 3: " (nothing for a scalar call, or a column of one value).
    pub fn at(&self, i: usize, one_value: bool) -> String {
        if self.dims.is_empty() || one_value {
            String::new()
        } else {
            format!("element {}: ", self.index(i))
        }
    }

    /// The error of element `i`: a `ValueError` naming the function, the element and the cause
    /// (the law's message names the parameter, its value and its valid range).
    pub fn error(&self, i: usize, message: impl std::fmt::Display) -> PyErr {
        PyValueError::new_err(format!("{}: {}{message}", self.function, self.at(i, false)))
    }
}

/// `f` of every element on the rayon pool, in input order; the first failing element (in input
/// order, whatever the thread count) is the error. The results are written in place, chunk by
/// chunk (no per-chunk vectors to join: a tenth of a vdW element's cost, callgrind).
pub fn evaluate<T: Copy + Default + Send>(
    n: usize,
    f: impl Fn(usize) -> Result<T, String> + Sync,
) -> Result<Vec<T>, (usize, String)> {
    let mut out = vec![T::default(); n];
    let failures: Vec<Option<(usize, String)>> = out
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(c, chunk)| {
            for (k, slot) in chunk.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                match f(i) {
                    Ok(v) => *slot = v,
                    Err(e) => return Some((i, e)),
                }
            }
            None
        })
        .collect();
    match failures.into_iter().flatten().next() {
        Some(e) => Err(e),
        None => Ok(out),
    }
}

/// The first unit slip of a column (`Quantity::check`), as one warning naming the element; the
/// column is scanned in parallel, the first slip in input order found whatever the threads.
pub fn slip(shape: &Shape, column: &Column<'_>, quantity: Quantity) -> Option<String> {
    let one = column.values.len() == 1;
    let n = if one { 1 } else { shape.len() };
    let first = (0..n)
        .into_par_iter()
        .with_min_len(CHUNK)
        .position_first(|i| quantity.check(column.at(i)).is_some())?;
    quantity
        .check(column.at(first))
        .map(|w| format!("{}{w}", shape.at(first, one)))
}

/// Says `warnings` as Python `UserWarning`s pointing at the user's call (two frames up: the
/// package's wrapper, then its caller); said before a call's error too, since a unit slip often
/// explains it.
pub fn say(py: Python<'_>, warnings: &[String]) -> PyResult<()> {
    let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
    for w in warnings {
        let text = std::ffi::CString::new(w.replace('\0', " "))
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        PyErr::warn(py, category.as_any(), &text, 2)?;
    }
    Ok(())
}

/// A vector as a numpy array (moved, not copied).
pub fn array(py: Python<'_>, v: Vec<f64>) -> Bound<'_, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}
