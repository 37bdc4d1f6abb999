//! A plain-text table with aligned columns for terminal output.

use std::fmt::Write;

/// Column alignment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    Left,
    Right,
}

/// A table of strings rendered with aligned columns.
#[derive(Clone, Debug, Default)]
pub struct Table {
    header: Vec<String>,
    align: Vec<Align>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with the given header; the first column is left aligned, the
    /// others right aligned (numbers).
    #[must_use]
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        let header: Vec<String> = header.into_iter().map(Into::into).collect();
        let align = (0..header.len())
            .map(|i| if i == 0 { Align::Left } else { Align::Right })
            .collect();
        Table {
            header,
            align,
            rows: Vec::new(),
        }
    }

    /// Sets the alignment of column `i`.
    #[must_use]
    pub fn align(mut self, i: usize, a: Align) -> Self {
        self.align[i] = a;
        self
    }

    /// Appends a row. Control characters in a cell (text from a file such as
    /// a rotor's or a motor's name) are escaped ([`crate::format::printable`]):
    /// they can neither break the table nor reach the terminal.
    pub fn row<S: Into<String>>(&mut self, cells: impl IntoIterator<Item = S>) {
        self.rows.push(
            cells
                .into_iter()
                .map(|c| {
                    let c: String = c.into();
                    match crate::format::printable(&c) {
                        std::borrow::Cow::Borrowed(_) => c,
                        std::borrow::Cow::Owned(e) => e,
                    }
                })
                .collect(),
        );
    }

    /// Renders the table; the header is underlined.
    #[must_use]
    pub fn render(&self) -> String {
        let ncol = self.header.len();
        let mut width = vec![0usize; ncol];
        for r in std::iter::once(&self.header).chain(&self.rows) {
            for (i, c) in r.iter().enumerate().take(ncol) {
                width[i] = width[i].max(c.chars().count());
            }
        }
        let mut out = String::new();
        let line = |out: &mut String, r: &[String]| {
            let mut s = String::new();
            for (i, (w, a)) in width.iter().zip(&self.align).enumerate() {
                let c = r.get(i).map(String::as_str).unwrap_or("");
                let pad = w - c.chars().count();
                if i > 0 {
                    s.push_str("  ");
                }
                match a {
                    Align::Left => {
                        s.push_str(c);
                        s.push_str(&" ".repeat(pad));
                    }
                    Align::Right => {
                        s.push_str(&" ".repeat(pad));
                        s.push_str(c);
                    }
                }
            }
            let _ = writeln!(out, "{}", s.trim_end());
        };
        line(&mut out, &self.header);
        let total: usize = width.iter().sum::<usize>() + 2 * ncol.saturating_sub(1);
        let _ = writeln!(out, "{}", "-".repeat(total));
        for r in &self.rows {
            line(&mut out, r);
        }
        out
    }
}

impl Table {
    /// [`Table::render`] with every line indented by `n` spaces.
    #[must_use]
    pub fn render_indented(&self, n: usize) -> String {
        let pad = " ".repeat(n);
        self.render()
            .lines()
            .map(|l| format!("{pad}{l}\n"))
            .collect()
    }
}

/// Formats a number with `sig` significant digits, plain or scientific,
/// whichever reads better ([`crate::format::table`]).
pub use crate::format::table as num;
