//! Recorded time series and CSV output.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use super::error::{Error, Result};

/// Row-major store of recorded samples; column 0 is `time`.
#[derive(Clone, Debug, Default)]
pub struct Recorder {
    columns: Vec<String>,
    data: Vec<f64>,
}

/// Summary statistics of one column.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColumnStats {
    pub min: f64,
    pub max: f64,
    pub mean: f64,
    /// Root mean square.
    pub rms: f64,
    /// Largest absolute value.
    pub max_abs: f64,
    pub first: f64,
    pub last: f64,
    /// Number of NaN or infinite samples (excluded from the other figures).
    pub non_finite: usize,
    pub count: usize,
}

impl ColumnStats {
    /// Statistics of a series; `None` if it is empty.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<ColumnStats> {
        let mut s = ColumnStats {
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            mean: 0.0,
            rms: 0.0,
            max_abs: 0.0,
            first: f64::NAN,
            last: f64::NAN,
            non_finite: 0,
            count: 0,
        };
        let (mut sum, mut sum_sq, mut n_finite) = (0.0, 0.0, 0usize);
        for v in values {
            if s.count == 0 {
                s.first = v;
            }
            s.last = v;
            s.count += 1;
            if !v.is_finite() {
                s.non_finite += 1;
                continue;
            }
            n_finite += 1;
            s.min = s.min.min(v);
            s.max = s.max.max(v);
            s.max_abs = s.max_abs.max(v.abs());
            sum += v;
            sum_sq += v * v;
        }
        if s.count == 0 {
            return None;
        }
        if n_finite > 0 {
            s.mean = sum / n_finite as f64;
            s.rms = (sum_sq / n_finite as f64).sqrt();
        } else {
            s.min = f64::NAN;
            s.max = f64::NAN;
            s.mean = f64::NAN;
            s.rms = f64::NAN;
        }
        Some(s)
    }
}

impl Recorder {
    /// A recorder with columns `time` followed by `columns`.
    pub fn new(columns: impl IntoIterator<Item = String>) -> Recorder {
        let mut cols = vec!["time".to_owned()];
        cols.extend(columns);
        Recorder {
            columns: cols,
            data: Vec::new(),
        }
    }

    /// Column names, `time` first.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Number of recorded rows.
    pub fn len(&self) -> usize {
        self.data.len() / self.columns.len().max(1)
    }

    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Append a row (`time` first); its length must equal `columns().len()`.
    /// Makes room for `rows` more rows (a run knows its length: growing the
    /// buffer by doubling copied up to 100 MB per run).
    pub fn reserve_rows(&mut self, rows: usize) {
        self.data.reserve(rows.saturating_mul(self.columns.len()));
    }

    pub fn push_row(&mut self, row: &[f64]) {
        assert_eq!(row.len(), self.columns.len(), "row length != column count");
        self.data.extend_from_slice(row);
    }

    /// Rows in time order, each `columns().len()` long.
    pub fn rows(&self) -> impl ExactSizeIterator<Item = &[f64]> + '_ {
        self.data.chunks_exact(self.columns.len().max(1))
    }

    pub fn row(&self, i: usize) -> Option<&[f64]> {
        self.rows().nth(i)
    }

    pub fn last_row(&self) -> Option<&[f64]> {
        let n = self.columns.len();
        (!self.data.is_empty()).then(|| &self.data[self.data.len() - n..])
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// One column as a vector, e.g. `column("a.y[1]")`.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.column_index(name)?;
        Some(self.rows().map(|r| r[j]).collect())
    }

    /// The time column.
    pub fn time(&self) -> Vec<f64> {
        self.rows().map(|r| r[0]).collect()
    }

    /// Summary statistics of a column.
    pub fn stats(&self, name: &str) -> Option<ColumnStats> {
        let j = self.column_index(name)?;
        ColumnStats::of(self.rows().map(|r| r[j]))
    }

    /// Write CSV: a header line, then one line per row, full f64 precision.
    pub fn write_csv<W: Write>(&self, w: W) -> io::Result<()> {
        let mut w = BufWriter::new(w);
        write_header(&mut w, &self.columns)?;
        let mut buf = String::new();
        for row in self.rows() {
            write_row(&mut w, &mut buf, row)?;
        }
        w.flush()
    }

    /// Write the CSV file at `path`, creating its parent directory.
    pub fn save_csv(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        let f = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        self.write_csv(f).map_err(|e| Error::io(path, e))
    }
}

/// Recorded rows written to a CSV file as they come, in the format of
/// [`Recorder::write_csv`]: memory stays constant however long the run, and
/// a run that stops (or a process that dies) leaves the rows written so far
/// (up to the buffer's 64 KiB when the process dies).
#[derive(Debug)]
pub struct CsvStream {
    path: PathBuf,
    out: BufWriter<File>,
    line: String,
    rows: usize,
}

impl CsvStream {
    /// Create (or truncate) the file at `path`, its parent directory too, and
    /// write the header.
    pub fn create(path: impl AsRef<Path>, columns: &[String]) -> Result<CsvStream> {
        let path = path.as_ref().to_path_buf();
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        let file = File::create(&path).map_err(|e| Error::io(&path, e))?;
        let mut out = BufWriter::with_capacity(1 << 16, file);
        write_header(&mut out, columns).map_err(|e| Error::io(&path, e))?;
        Ok(CsvStream {
            path,
            out,
            line: String::new(),
            rows: 0,
        })
    }

    /// Append one row (time first, as the header).
    pub fn push_row(&mut self, row: &[f64]) -> Result<()> {
        write_row(&mut self.out, &mut self.line, row).map_err(|e| Error::io(&self.path, e))?;
        self.rows += 1;
        Ok(())
    }

    /// Rows written so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The file written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flush and close the file; returns its path and the number of rows.
    pub fn finish(mut self) -> Result<(PathBuf, usize)> {
        self.out.flush().map_err(|e| Error::io(&self.path, e))?;
        Ok((self.path, self.rows))
    }
}

fn write_header<W: Write>(w: &mut W, columns: &[String]) -> io::Result<()> {
    for (i, c) in columns.iter().enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        write_csv_field(w, c)?;
    }
    w.write_all(b"\n")
}

/// One CSV line of `row`, formatted in `line` (reused, to allocate once).
fn write_row<W: Write>(w: &mut W, line: &mut String, row: &[f64]) -> io::Result<()> {
    line.clear();
    for (i, v) in row.iter().enumerate() {
        if i > 0 {
            line.push(',');
        }
        push_f64(line, *v);
    }
    line.push('\n');
    w.write_all(line.as_bytes())
}

fn write_csv_field<W: Write>(w: &mut W, s: &str) -> io::Result<()> {
    if s.contains([',', '"', '\n', '\r']) {
        write!(w, "\"{}\"", s.replace('"', "\"\""))
    } else {
        w.write_all(s.as_bytes())
    }
}

/// Shortest round-trip representation of `v` (Rust's `Display`/`LowerExp` for
/// f64 both round-trip exactly); exponent form for very small or large magnitudes.
pub fn format_f64(v: f64) -> String {
    let mut s = String::new();
    push_f64(&mut s, v);
    s
}

fn push_f64(buf: &mut String, v: f64) {
    use std::fmt::Write as _;
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-5..1e16).contains(&a) {
        let _ = write!(buf, "{v}");
    } else {
        let _ = write!(buf, "{v:e}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stream_writes_what_the_recorder_writes() {
        let columns = ["time", "a,b", "say \"hi\"", "c"].map(String::from);
        let rows = [
            [0.0, 1.5, -2e-7, f64::NAN],
            [1e-3, 1e17, f64::INFINITY, -0.0],
        ];
        let mut recorder = Recorder::new(columns[1..].iter().cloned());
        let path = std::env::temp_dir().join(format!("cosim-stream-{}.csv", std::process::id()));
        let mut stream = CsvStream::create(&path, recorder.columns()).unwrap();
        for row in &rows {
            recorder.push_row(row);
            stream.push_row(row).unwrap();
        }
        assert_eq!(stream.rows(), 2);
        assert_eq!(stream.finish().unwrap(), (path.clone(), 2));
        let mut expected = Vec::new();
        recorder.write_csv(&mut expected).unwrap();
        let written = std::fs::read(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        assert_eq!(
            String::from_utf8(written).unwrap(),
            String::from_utf8(expected).unwrap()
        );
    }
}
