//! HOO, hierarchical optimistic optimisation (Bubeck, Munos, Stoltz,
//! Szepesvari, "X-armed bandits"; applied to planning as HOOT by Mansley,
//! Weinstein, Littman, ICAPS 2011), over the input box, as SPEC section 1
//! sets it up.
//!
//! A binary tree covers U; a node at depth `h` splits its cell at the
//! midpoint of dimension `h mod d_u`. Each round descends by the largest
//! `B`, samples Q uniformly in the reached cell, and updates the path:
//! `U = mean + sqrt(2 ln n / n_node) + nu1 rho^h`, `B = min(U, max(B_children))`,
//! unvisited nodes `B = +inf`, with `nu1 = sqrt(d_u) / 2`, `rho = 2^(-1/d_u)`.
//! Q is normalised by the range of the values seen so far, since HOO's
//! confidence terms assume rewards in [0, 1]. Only the nodes on the played
//! path are refreshed each round (the usual O(log n) variant). The
//! recommendation follows the children of highest mean from the root.

use super::InputBox;
use rand::rngs::StdRng;
use rand::RngExt;

struct Node {
    depth: usize,
    count: u64,
    sum: f64,
    b: f64,
    children: Option<[usize; 2]>,
}

impl Node {
    fn new(depth: usize) -> Self {
        Self {
            depth,
            count: 0,
            sum: 0.0,
            b: f64::INFINITY,
            children: None,
        }
    }

    fn mean(&self) -> f64 {
        self.sum / self.count as f64
    }
}

/// The HOO tree with its cells stored flat (`2 d_u` numbers per node).
struct Tree {
    nodes: Vec<Node>,
    cells: Vec<f64>,
    d: usize,
}

impl Tree {
    fn new(bounds: &InputBox) -> Self {
        let mut cells = bounds.lower().to_vec();
        cells.extend_from_slice(bounds.upper());
        Self {
            nodes: vec![Node::new(0)],
            cells,
            d: bounds.dim(),
        }
    }

    fn cell(&self, node: usize) -> (&[f64], &[f64]) {
        let start = node * 2 * self.d;
        let (lo, hi) = self.cells[start..start + 2 * self.d].split_at(self.d);
        (lo, hi)
    }

    /// Splits `node`'s cell at the midpoint of dimension `depth mod d`.
    fn expand(&mut self, node: usize) -> [usize; 2] {
        let depth = self.nodes[node].depth;
        let axis = depth % self.d;
        let (lo, hi) = self.cell(node);
        let (lo, hi) = (lo.to_vec(), hi.to_vec());
        let mid = 0.5 * (lo[axis] + hi[axis]);
        let mut children = [0; 2];
        for (side, child) in children.iter_mut().enumerate() {
            let (mut clo, mut chi) = (lo.clone(), hi.clone());
            if side == 0 {
                chi[axis] = mid;
            } else {
                clo[axis] = mid;
            }
            self.cells.extend_from_slice(&clo);
            self.cells.extend_from_slice(&chi);
            *child = self.nodes.len();
            self.nodes.push(Node::new(depth + 1));
        }
        self.nodes[node].children = Some(children);
        children
    }
}

/// Runs HOO for `budget` samples of Q (the last one evaluates the
/// recommendation) and returns the recommended input and Q there.
pub fn hoo(
    q: &mut impl FnMut(&[f64]) -> f64,
    bounds: &InputBox,
    budget: u64,
    rng: &mut StdRng,
) -> (Vec<f64>, f64) {
    let d = bounds.dim();
    let nu1 = (d as f64).sqrt() / 2.0;
    let rho = 2f64.powf(-1.0 / d as f64);
    let mut tree = Tree::new(bounds);
    let (mut q_min, mut q_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut u = vec![0.0; d];
    let mut path = Vec::new();
    for round in 1..budget {
        // Descend by B; expand a played leaf.
        path.clear();
        let mut node = 0;
        path.push(node);
        while tree.nodes[node].count > 0 {
            let [a, b] = match tree.nodes[node].children {
                Some(c) => c,
                None => tree.expand(node),
            };
            let (ba, bb) = (tree.nodes[a].b, tree.nodes[b].b);
            node = if ba > bb || (ba == bb && rng.random::<bool>()) {
                a
            } else {
                b
            };
            path.push(node);
        }
        let (lo, hi) = tree.cell(node);
        for i in 0..d {
            u[i] = lo[i] + (hi[i] - lo[i]) * rng.random::<f64>();
        }
        let value = q(&u);
        let value = if value.is_finite() {
            value
        } else {
            f64::MIN / 4.0
        };
        q_min = q_min.min(value);
        q_max = q_max.max(value);
        for &n in &path {
            tree.nodes[n].count += 1;
            tree.nodes[n].sum += value;
        }
        // Refresh U and B bottom-up along the path.
        let range = if q_max > q_min { q_max - q_min } else { 1.0 };
        let ln_n = (round as f64).ln();
        for &n in path.iter().rev() {
            let node = &tree.nodes[n];
            let upper = (node.mean() - q_min) / range
                + (2.0 * ln_n / node.count as f64).sqrt()
                + nu1 * rho.powi(node.depth as i32);
            let b = match node.children {
                Some([a, b]) => upper.min(tree.nodes[a].b.max(tree.nodes[b].b)),
                None => upper,
            };
            tree.nodes[n].b = b;
        }
    }
    // Recommend: follow the visited child of highest mean.
    let mut node = 0;
    while let Some(children) = tree.nodes[node].children {
        let visited = children.into_iter().filter(|&c| tree.nodes[c].count > 0);
        match visited.max_by(|&a, &b| tree.nodes[a].mean().total_cmp(&tree.nodes[b].mean())) {
            Some(c) => node = c,
            None => break,
        }
    }
    let (lo, hi) = tree.cell(node);
    let centre: Vec<f64> = lo.iter().zip(hi).map(|(l, h)| 0.5 * (l + h)).collect();
    let value = q(&centre);
    (centre, value)
}
