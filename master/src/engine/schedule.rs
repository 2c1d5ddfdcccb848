//! Ordering of the output -> input exchange at a communication point, and
//! algebraic-loop detection.
//!
//! A link `a.y -> b.u` *depends on* a link `c.z -> a.v` when output `a.y` has direct
//! feedthrough from input `a.v` (ModelStructure/Outputs `dependencies`): `a.v` must
//! be set before `a.y` is read. Links are grouped into levels: level 0 holds the
//! links whose source depends on no connected input (outputs without feedthrough,
//! e.g. a state), level n+1 the links that depend on links of level <= n.
//! A cycle in this relation is an algebraic loop and is refused.

use super::connections::VarRef;
use super::error::{Error, Result};

/// Which inputs of its own instance an output depends on directly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Feedthrough {
    /// `dependencies=""`: the output depends on no input at the same instant.
    None,
    /// No `dependencies` attribute (or no ModelStructure entry): every input.
    All,
    /// The listed input variable names.
    Inputs(Vec<String>),
}

impl Feedthrough {
    pub fn includes(&self, input: &str) -> bool {
        match self {
            Feedthrough::None => false,
            Feedthrough::All => true,
            Feedthrough::Inputs(v) => v.iter().any(|n| n == input),
        }
    }
}

/// A connection as seen by the scheduler.
#[derive(Clone, Debug)]
pub struct Link {
    pub from: VarRef,
    pub to: VarRef,
    /// Feedthrough of `from.var` with respect to the inputs of `from.instance`.
    pub feedthrough: Feedthrough,
}

/// Group links into exchange levels (indices into `links`), in dependency order.
///
/// Returns [`Error::AlgebraicLoop`] naming the variables of the cycle.
pub fn schedule(links: &[Link]) -> Result<Vec<Vec<usize>>> {
    let n = links.len();
    // deps[j] = links that must be exchanged before link j.
    let deps: Vec<Vec<usize>> = links
        .iter()
        .map(|lj| {
            (0..n)
                .filter(|&i| {
                    links[i].to.instance == lj.from.instance
                        && lj.feedthrough.includes(&links[i].to.var)
                })
                .collect()
        })
        .collect();

    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Active,
        Done,
    }
    let mut mark = vec![Mark::New; n];
    let mut level = vec![0usize; n];
    let mut stack: Vec<usize> = Vec::new();

    fn visit(
        j: usize,
        deps: &[Vec<usize>],
        mark: &mut [Mark],
        level: &mut [usize],
        stack: &mut Vec<usize>,
        links: &[Link],
    ) -> Result<()> {
        match mark[j] {
            Mark::Done => return Ok(()),
            Mark::Active => {
                let pos = stack.iter().position(|&s| s == j).expect("on stack");
                let seg = &stack[pos..];
                let mut flow = vec![seg[0]];
                flow.extend(seg[1..].iter().rev());
                let mut cycle = Vec::new();
                for &l in &flow {
                    cycle.push(links[l].from.to_string());
                    cycle.push(links[l].to.to_string());
                }
                cycle.push(links[flow[0]].from.to_string());
                return Err(Error::AlgebraicLoop { cycle });
            }
            Mark::New => {}
        }
        mark[j] = Mark::Active;
        stack.push(j);
        let mut lv = 0;
        for &i in &deps[j] {
            visit(i, deps, mark, level, stack, links)?;
            lv = lv.max(level[i] + 1);
        }
        stack.pop();
        level[j] = lv;
        mark[j] = Mark::Done;
        Ok(())
    }

    for j in 0..n {
        visit(j, &deps, &mut mark, &mut level, &mut stack, links)?;
    }
    let n_levels = level.iter().map(|l| l + 1).max().unwrap_or(0);
    let mut out = vec![Vec::new(); n_levels];
    for (j, &l) in level.iter().enumerate() {
        out[l].push(j);
    }
    Ok(out)
}
