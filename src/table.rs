//! [`Table`]: named columns of numbers and words, written as CSV or JSON.
//! The lab's exports (a trajectory, a learning curve, a grid, a table of
//! metrics) and the CLI's `--csv` files are built as tables, so both write
//! the same format.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::task::rollout::Trajectory;

/// Rows of cells under named columns. A cell is a number, a word, a
/// boolean or `null` (empty in CSV: a value that does not exist, such as
/// the input after the last state).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Table {
    /// The column names, in order.
    pub columns: Vec<String>,
    /// The rows, each as long as `columns`.
    pub rows: Vec<Vec<Value>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new<S: AsRef<str>>(columns: &[S]) -> Self {
        Self {
            columns: columns.iter().map(|c| c.as_ref().to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// Adds a row; a short row is filled with `null`, a long one cut.
    pub fn push(&mut self, mut row: Vec<Value>) {
        row.resize(self.columns.len(), Value::Null);
        self.rows.push(row);
    }

    /// The table as CSV: a header line, then one line per row. Numbers are
    /// written as Rust writes them (shortest form that reads back the same),
    /// `null` as nothing; a word with a comma, quote or line break is quoted.
    pub fn to_csv(&self) -> String {
        let mut text = String::new();
        let line = |text: &mut String, cells: &mut dyn Iterator<Item = String>| {
            let cells: Vec<String> = cells.collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        };
        line(&mut text, &mut self.columns.iter().map(|c| quoted(c)));
        for row in &self.rows {
            line(&mut text, &mut row.iter().map(csv_cell));
        }
        text
    }

    /// The table as JSON: `{"columns": [...], "rows": [[...], ...]}`.
    pub fn to_json(&self) -> String {
        // Strings, numbers and nulls always serialise.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

fn csv_cell(cell: &Value) -> String {
    match cell {
        Value::Null => String::new(),
        Value::Number(n) => match (n.as_u64(), n.as_i64(), n.as_f64()) {
            (Some(u), _, _) => u.to_string(),
            (None, Some(i), _) => i.to_string(),
            (None, None, Some(x)) => x.to_string(),
            _ => n.to_string(),
        },
        Value::String(s) => quoted(s),
        other => quoted(&other.to_string()),
    }
}

fn quoted(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

/// A number cell; `null` for NaN or an infinity (JSON has neither).
pub fn number(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

/// A trajectory as a table: `t`, the state columns and the input columns,
/// one row per step (the input is empty on the last row, which has none).
pub fn trajectory_table(
    trajectory: &Trajectory,
    state_names: &[&str],
    input_names: &[&str],
) -> Table {
    let mut columns = vec!["t"];
    columns.extend_from_slice(state_names);
    columns.extend_from_slice(input_names);
    let mut table = Table::new(&columns);
    for row in &trajectory.rows {
        let mut cells = vec![number(row.t_s)];
        cells.extend(row.x.iter().map(|&v| number(v)));
        match &row.u {
            Some(u) => cells.extend(u.iter().map(|&v| number(v))),
            None => cells.extend(input_names.iter().map(|_| Value::Null)),
        }
        table.push(cells);
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::rollout::TrajectoryRow;
    use serde_json::json;

    #[test]
    fn csv_writes_numbers_words_and_gaps() {
        let mut table = Table::new(&["policy", "t (s)", "note"]);
        table.push(vec![json!("Convex Sum"), json!(9.64), json!("a, \"b\"")]);
        table.push(vec![json!("HOO"), number(f64::NAN)]);
        assert_eq!(
            table.to_csv(),
            "policy,t (s),note\nConvex Sum,9.64,\"a, \"\"b\"\"\"\nHOO,,\n"
        );
        let back: Table = serde_json::from_str(&table.to_json()).unwrap();
        assert_eq!(back, table);
    }

    #[test]
    fn a_trajectory_has_one_row_per_step_and_no_last_input() {
        let trajectory = Trajectory {
            rows: vec![
                TrajectoryRow {
                    t_s: 0.0,
                    x: vec![1.0, 2.0],
                    u: Some(vec![0.5]),
                },
                TrajectoryRow {
                    t_s: 0.05,
                    x: vec![1.5, 2.0],
                    u: None,
                },
            ],
            end: None,
            samples: 0,
        };
        let csv = trajectory_table(&trajectory, &["a", "b"], &["u"]).to_csv();
        assert_eq!(csv, "t,a,b,u\n0,1,2,0.5\n0.05,1.5,2,\n");
    }
}
