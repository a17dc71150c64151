//! One best-first branch and bound for every search of the workspace (the
//! cells of curve discrepancy, the 2D extreme strips and 4D cells, the star
//! bounds of point sets, the extreme discrepancy of floor plans), and the
//! extended line their boxes live on.
//!
//! The split follows argmin's separation of problem and solver: a
//! [`Problem`] knows only how to bound a node ([`Problem::bound`], a
//! certified upper bound of everything the node holds) and how to expand it
//! ([`Problem::expand`]: its children, the best value it attained, and what
//! it settled itself). The [`Driver`] owns everything else, once:
//!
//! * **Order.** A heap of open nodes, largest bound first, ties broken by
//!   the order of creation (the earlier first), so the order depends on
//!   neither the thread count nor the heap's internals.
//! * **Batches.** Up to [`Driver::batch`] nodes are taken from the heap and
//!   expanded in parallel against the lower bound at the start of the batch;
//!   their expansions are merged in batch order: first every value found
//!   (the lower bound rises), then every child. Batches, expansions and
//!   merges do not depend on the thread count, so neither does the result
//!   (bitwise), whatever [`Par`] says.
//! * **Pruning, one rule.** A node is discarded when its bound is at most
//!   `lower + tol` ([`Driver::tol`]: the requested gap of a certified
//!   search, the rounding tolerance of the bounds of an exact one), when it
//!   is created and when it is taken from the heap; the bounds of the nodes
//!   discarded are kept (`settled`), so the upper bound returned covers
//!   them. The search ends when no open node is above `lower + tol`.
//! * **Budget, per node.** Before each node is expanded the [`Meter`] is
//!   asked whether the time is up or the caller cancelled; a node not
//!   expanded goes back to the heap and the search stops after the batch.
//!   The work limit counts the units each expansion reports
//!   ([`Expansion::work`]) and is applied node by node in batch order (so a
//!   work limit stops at the same node whatever the threads): the first
//!   expansion that would pass it is discarded with the rest of its batch,
//!   and their nodes' bounds enter the upper bound.
//! * **Result.** An [`Outcome`]: the lower bound (the best value attained)
//!   and what attained it, a certified upper bound (the largest bound of
//!   every node not resolved: open, settled, discarded or a leaf), the
//!   leaves the problem declined to refine, the work done and why the
//!   search stopped early, if it did.
//!
//! # Extended line
//!
//! A box edge at `v` holds what lies on the line `x = v` or not, depending
//! on whether it is closed; every value `v` therefore has two copies
//! `v^- < v^+` ([`Ext`]): an upper edge at `v^+` holds what lies on
//! `x = v`, one at `v^-` does not; a lower edge at `v^-` holds it, one at
//! `v^+` does not. `[0^-, 1^+]` holds every closed, open and half-open box
//! and every limit of boxes, and an interval ([`Interval`]) split at `x`
//! becomes `[lo, x^-]` and `[x^+, hi]` (docs/MATH.md section 2.5).

use crate::{Meter, Par, ParError, Stop};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Exact equality of coordinates: the geometry of boxes needs exact ties (a
/// segment lying in a box face, an endpoint on a split line), not a
/// tolerance.
#[allow(clippy::float_cmp)]
#[inline]
pub fn same(a: f64, b: f64) -> bool {
    a == b
}

/// A point of the extended line: `x^+` (`plus`) or `x^-` (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ext {
    /// The value.
    pub x: f64,
    /// Which copy: `x^+` (`true`) or `x^-`.
    pub plus: bool,
}

impl Ext {
    /// `x^-`.
    pub const fn minus(x: f64) -> Self {
        Ext { x, plus: false }
    }

    /// `x^+`.
    pub const fn plus(x: f64) -> Self {
        Ext { x, plus: true }
    }

    /// The order of the extended line: by value, then `x^- < x^+`.
    pub fn le(self, o: Ext) -> bool {
        self.x < o.x || (same(self.x, o.x) && (!self.plus || o.plus))
    }

    /// Whether what lies on the line `coordinate = v` is inside an upper
    /// edge at `self` (`v < x`, or `v = x` and the edge is `x^+`).
    #[inline]
    pub fn holds_below(self, v: f64) -> bool {
        v < self.x || (same(v, self.x) && self.plus)
    }

    /// Whether what lies on the line `coordinate = v` is inside a lower
    /// edge at `self` (`x < v`, or `v = x` and the edge is `x^-`).
    #[inline]
    pub fn holds_above(self, v: f64) -> bool {
        self.x < v || (same(self.x, v) && !self.plus)
    }
}

/// A closed interval `[lo, hi]` of the extended line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: Ext,
    /// Upper end.
    pub hi: Ext,
}

impl Interval {
    /// `hi.x - lo.x`.
    pub fn width(&self) -> f64 {
        self.hi.x - self.lo.x
    }

    /// Whether what lies on the line `coordinate = v` is inside the box
    /// edges `[lo, hi]`.
    #[inline]
    pub fn holds(&self, v: f64) -> bool {
        self.lo.holds_above(v) && self.hi.holds_below(v)
    }
}

/// A branch and bound problem: how to bound a node and how to expand it
/// (module docs). Everything else is the [`Driver`]'s.
pub trait Problem: Sync {
    /// A node of the search (a family of candidates).
    type Node: Send;
    /// What attains a value (a box, or `()` when only the value matters).
    type Found: Send;

    /// A certified upper bound of the values of every candidate the node
    /// holds.
    fn bound(&self, node: &Self::Node) -> f64;

    /// Expand a node against the lower bound `at.lower`: its children (their
    /// bounds may exceed the node's: the driver does not cap them), the best
    /// value attained, what it resolved itself.
    fn expand(&self, node: Self::Node, at: &At<'_>) -> Expansion<Self::Node, Self::Found>;
}

/// What an expansion may read: the lower bound at the start of its batch,
/// the number of open nodes then, the meter (for long expansions that stop
/// themselves; the driver asks it before every node anyway).
#[derive(Clone, Copy, Debug)]
pub struct At<'a> {
    /// The lower bound at the start of the batch.
    pub lower: f64,
    /// Open nodes at the start of the batch (before it was taken).
    pub open: usize,
    /// The budget.
    pub meter: &'a Meter,
}

/// What expanding a node gave.
#[derive(Debug)]
pub struct Expansion<N, F> {
    /// Nodes to search (the driver prunes or queues them).
    pub children: Vec<N>,
    /// The best value attained and what attains it.
    pub found: Option<(f64, F)>,
    /// Largest bound of what the expansion resolved or discarded itself
    /// (`-inf`: nothing).
    pub settled: f64,
    /// Nodes the problem does not refine, returned to the caller in
    /// [`Outcome::leaves`] unless pruned by the final lower bound.
    pub leaves: Vec<N>,
    /// Units of work done (what the work limit counts).
    pub work: u64,
}

impl<N, F> Expansion<N, F> {
    /// Nothing found, no child, no work.
    pub fn empty() -> Self {
        Expansion {
            children: Vec::new(),
            found: None,
            settled: f64::NEG_INFINITY,
            leaves: Vec::new(),
            work: 0,
        }
    }

    /// The roots of a search, with the work their evaluation took.
    pub fn roots(children: Vec<N>, work: u64) -> Self {
        Expansion {
            children,
            work,
            ..Expansion::empty()
        }
    }

    /// A node resolved with this bound (solved, or impossible to refine).
    pub fn settle(bound: f64, work: u64) -> Self {
        Expansion {
            settled: bound,
            work,
            ..Expansion::empty()
        }
    }

    /// A node kept as a leaf for the caller.
    pub fn leaf(node: N) -> Self {
        Expansion {
            leaves: vec![node],
            ..Expansion::empty()
        }
    }

    /// The same expansion with a value attained (the larger is kept; the
    /// earlier on ties).
    pub fn with_found(mut self, value: f64, what: F) -> Self {
        if self.found.as_ref().is_none_or(|f| value > f.0) {
            self.found = Some((value, what));
        }
        self
    }
}

/// The end of a search.
#[derive(Debug)]
pub struct Outcome<N, F> {
    /// The best value attained (or the starting lower bound).
    pub lower: f64,
    /// What attains [`Outcome::lower`] (`None`: the starting lower bound).
    pub found: Option<F>,
    /// A certified upper bound: at least `lower` and the bound of every
    /// node not resolved.
    pub upper: f64,
    /// The leaves above `lower + tol`, in the order they were met.
    pub leaves: Vec<N>,
    /// Work done, with the work spent before the search
    /// ([`Driver::work`]).
    pub work: u64,
    /// Why the search stopped before it finished (`None`: no open node is
    /// above `lower + tol`).
    pub stop: Option<Stop>,
}

/// The one best-first branch and bound (module docs).
#[derive(Clone, Copy, Debug)]
pub struct Driver<'a> {
    /// Nodes expanded per batch (fixed: results do not depend on threads).
    pub batch: usize,
    /// Pruning tolerance: a node whose bound is at most `lower + tol` is
    /// discarded.
    pub tol: f64,
    /// Threads for the expansions of a batch.
    pub par: Par,
    /// The budget (time, work, cancellation).
    pub meter: &'a Meter,
    /// Work already spent (earlier phases sharing the meter's work limit).
    pub work: u64,
}

/// A heap entry: largest bound first, then the earliest created.
struct Open<N> {
    bound: f64,
    seq: u64,
    node: N,
}

impl<N> PartialEq for Open<N> {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o).is_eq()
    }
}
impl<N> Eq for Open<N> {}
impl<N> PartialOrd for Open<N> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<N> Ord for Open<N> {
    fn cmp(&self, o: &Self) -> Ordering {
        self.bound
            .total_cmp(&o.bound)
            .then_with(|| o.seq.cmp(&self.seq))
    }
}

/// The state of a running search.
struct State<N, F> {
    heap: BinaryHeap<Open<N>>,
    seq: u64,
    lower: f64,
    found: Option<F>,
    settled: f64,
    leaves: Vec<(f64, N)>,
    work: u64,
    stop: Option<Stop>,
}

impl<N, F> State<N, F> {
    /// Queue a node, or settle it when it is pruned.
    fn offer(&mut self, bound: f64, node: N, tol: f64) {
        if bound <= self.lower + tol {
            self.settled = self.settled.max(bound);
        } else {
            self.seq += 1;
            self.heap.push(Open {
                bound,
                seq: self.seq,
                node,
            });
        }
    }
}

impl<'a> Driver<'a> {
    /// A driver of a search that has spent no work yet.
    pub fn new(batch: usize, tol: f64, par: Par, meter: &'a Meter) -> Self {
        Driver {
            batch,
            tol,
            par,
            meter,
            work: 0,
        }
    }

    /// [`Driver::run`] inside the driver's thread pool ([`Par::install`]).
    pub fn run_in_pool<P: Problem>(
        &self,
        problem: &P,
        lower: f64,
        first: Expansion<P::Node, P::Found>,
    ) -> Result<Outcome<P::Node, P::Found>, ParError>
    where
        Expansion<P::Node, P::Found>: Send,
        Outcome<P::Node, P::Found>: Send,
    {
        self.par.install(|| self.run(problem, lower, first))
    }

    /// Run the search from the lower bound `lower` and the expansion `first`
    /// (the roots and whatever their evaluation attained).
    pub fn run<P: Problem>(
        &self,
        problem: &P,
        lower: f64,
        first: Expansion<P::Node, P::Found>,
    ) -> Outcome<P::Node, P::Found> {
        let mut st = State {
            heap: BinaryHeap::new(),
            seq: 0,
            lower,
            found: None,
            settled: f64::NEG_INFINITY,
            leaves: Vec::new(),
            work: self.work,
            stop: None,
        };
        // the roots' evaluation is done: counted, never discarded
        st.work += first.work;
        let mut merged = vec![(f64::INFINITY, Ok(Expansion { work: 0, ..first }))];
        loop {
            self.merge(problem, &mut st, merged);
            let live = st
                .heap
                .peek()
                .is_some_and(|o| o.bound > st.lower + self.tol);
            if !live || st.stop.is_some() {
                break;
            }
            st.stop = self.meter.check(st.work);
            if st.stop.is_some() {
                break;
            }
            let at = At {
                lower: st.lower,
                open: st.heap.len(),
                meter: self.meter,
            };
            let mut batch = Vec::with_capacity(self.batch.min(st.heap.len()));
            while batch.len() < self.batch {
                match st.heap.peek() {
                    Some(o) if o.bound > st.lower + self.tol => batch.extend(st.heap.pop()),
                    _ => break,
                }
            }
            let go = |o: Open<P::Node>| {
                if self.meter.interrupted().is_some() {
                    (o.bound, Err(o.node))
                } else {
                    (o.bound, Ok(problem.expand(o.node, &at)))
                }
            };
            merged = self.par.map(batch, go);
        }
        let top = st.heap.peek().map_or(f64::NEG_INFINITY, |o| o.bound);
        let lower = st.lower;
        let tol = self.tol;
        let mut upper = st.settled.max(top).max(lower);
        let mut leaves = Vec::with_capacity(st.leaves.len());
        for (b, n) in st.leaves {
            upper = upper.max(b);
            if b > lower + tol {
                leaves.push(n);
            }
        }
        Outcome {
            lower,
            found: st.found,
            upper,
            leaves,
            work: st.work,
            stop: st.stop,
        }
    }

    /// Merge the expansions of a batch in batch order: the work limit node
    /// by node, then the values found, then the children.
    #[allow(clippy::type_complexity)]
    fn merge<P: Problem>(
        &self,
        problem: &P,
        st: &mut State<P::Node, P::Found>,
        batch: Vec<(f64, Result<Expansion<P::Node, P::Found>, P::Node>)>,
    ) {
        let limit = self.meter.work_limit();
        let mut kept = Vec::with_capacity(batch.len());
        for (bound, e) in batch {
            match e {
                _ if st.stop == Some(Stop::Work) => st.settled = st.settled.max(bound),
                Ok(e)
                    if e.work > 0 && limit.is_some_and(|l| st.work.saturating_add(e.work) > l) =>
                {
                    st.stop = Some(Stop::Work);
                    st.settled = st.settled.max(bound);
                }
                Ok(e) => {
                    st.work += e.work;
                    kept.push(Ok(e));
                }
                Err(node) => {
                    if st.stop.is_none() {
                        st.stop = self.meter.interrupted();
                    }
                    kept.push(Err((bound, node)));
                }
            }
        }
        for e in kept.iter_mut().flatten() {
            if let Some((v, f)) = e.found.take()
                && v > st.lower
            {
                st.lower = v;
                st.found = Some(f);
            }
        }
        for e in kept {
            match e {
                Ok(e) => {
                    st.settled = st.settled.max(e.settled);
                    for c in e.children {
                        let b = problem.bound(&c);
                        st.offer(b, c, self.tol);
                    }
                    for l in e.leaves {
                        let b = problem.bound(&l);
                        st.leaves.push((b, l));
                    }
                }
                Err((bound, node)) => {
                    st.seq += 1;
                    st.heap.push(Open {
                        bound,
                        seq: st.seq,
                        node,
                    });
                }
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // bitwise equality across thread counts is the point
mod tests {
    use super::*;
    use crate::Budget;
    use std::sync::atomic::AtomicBool;
    use std::sync::Arc;

    /// `f(x) = sin(0.37 x) + 0.5 sin(1.91 x) + 0.3 sin(7.3 x)`, Lipschitz
    /// with constant `L = 0.37 + 0.955 + 2.19`.
    fn f(x: f64) -> f64 {
        (0.37 * x).sin() + 0.5 * (1.91 * x).sin() + 0.3 * (7.3 * x).sin()
    }
    const LIP: f64 = 0.37 + 0.955 + 2.19;
    const N: u64 = 4096;

    /// The maximum of `f` over the integers `0..=N`: a node is an integer
    /// range `[a, b]`, bounded by `max(f(a), f(b)) + L (b - a) / 2`
    /// (Lipschitz); an expansion halves it and evaluates the new ends (two
    /// units of work); a range of two integers is solved.
    struct MaxOfF;

    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Range(u64, u64);

    impl Problem for MaxOfF {
        type Node = Range;
        type Found = u64;

        fn bound(&self, r: &Range) -> f64 {
            let (a, b) = (r.0 as f64, r.1 as f64);
            f(a).max(f(b)) + LIP * (b - a) / 2.0
        }

        fn expand(&self, r: Range, _: &At<'_>) -> Expansion<Range, u64> {
            if r.1 - r.0 <= 1 {
                let (fa, fb) = (f(r.0 as f64), f(r.1 as f64));
                let e = Expansion::settle(fa.max(fb), 1).with_found(fa, r.0);
                return e.with_found(fb, r.1);
            }
            let m = (r.0 + r.1) / 2;
            Expansion::roots(vec![Range(r.0, m), Range(m, r.1)], 2).with_found(f(m as f64), m)
        }
    }

    fn brute() -> (f64, u64) {
        (0..=N).fold((f64::NEG_INFINITY, 0), |b, i| {
            let v = f(i as f64);
            if v > b.0 {
                (v, i)
            } else {
                b
            }
        })
    }

    fn search(tol: f64, budget: &Budget, par: Par) -> Outcome<Range, u64> {
        let meter = budget.start();
        let d = Driver {
            batch: 16,
            tol,
            par,
            meter: &meter,
            work: 0,
        };
        let first = Expansion::roots(vec![Range(0, N)], 2)
            .with_found(f(0.0), 0)
            .with_found(f(N as f64), N);
        par.install(|| d.run(&MaxOfF, f64::NEG_INFINITY, first))
            .unwrap()
    }

    fn same(a: &Outcome<Range, u64>, b: &Outcome<Range, u64>) {
        assert_eq!(
            (
                a.lower.to_bits(),
                a.upper.to_bits(),
                a.found,
                a.work,
                a.stop
            ),
            (
                b.lower.to_bits(),
                b.upper.to_bits(),
                b.found,
                b.work,
                b.stop
            )
        );
    }

    /// Run to the end: the brute-force maximum and its argument, whatever
    /// the threads; to a gap: bounds that bracket it within the gap.
    #[test]
    fn the_search_finds_the_brute_force_maximum() {
        let (best, at) = brute();
        let none = Budget::unlimited();
        let s = search(1e-12, &none, Par::Seq);
        assert_eq!(s.stop, None);
        assert_eq!((s.lower, s.found), (best, Some(at)));
        assert!(s.upper >= best && s.upper <= best + 1e-12, "{s:?}");
        same(&s, &search(1e-12, &none, Par::threads_n(3)));
        let g = search(0.05, &none, Par::Seq);
        assert_eq!(g.stop, None);
        assert!(g.lower <= best && best <= g.upper && g.upper - g.lower <= 0.05);
        assert!(g.work < s.work, "{} {}", g.work, s.work);
        same(&g, &search(0.05, &none, Par::threads_n(3)));
    }

    /// A work limit stops at the same node whatever the threads, spends at
    /// most the limit and leaves less than one expansion of it unspent
    /// (checked node by node, not per batch of 16); the bounds bracket the
    /// maximum.
    #[test]
    fn a_work_limit_stops_node_by_node() {
        let (best, _) = brute();
        for limit in [0, 1, 2, 51, 200] {
            let w = Budget::work(limit);
            let s = search(1e-12, &w, Par::Seq);
            assert_eq!(s.stop, Some(Stop::Work), "{limit}");
            assert!(
                s.work <= limit.max(2) && s.work + 2 > limit,
                "{limit}: {}",
                s.work
            );
            assert!(s.lower <= best && best <= s.upper, "{limit}: {s:?}");
            same(&s, &search(1e-12, &w, Par::threads_n(3)));
        }
    }

    /// A raised cancellation flag or a spent deadline stops before any
    /// expansion: the roots' bound comes back.
    #[test]
    fn cancellation_and_time_stop_at_once() {
        let (best, _) = brute();
        let root = MaxOfF.bound(&Range(0, N));
        let flag = Arc::new(AtomicBool::new(true));
        for (b, stop) in [
            (Budget::unlimited().with_cancel(flag), Stop::Cancelled),
            (Budget::time(std::time::Duration::ZERO), Stop::Time),
        ] {
            let s = search(1e-12, &b, Par::threads_n(2));
            assert_eq!((s.stop, s.work, s.upper), (Some(stop), 2, root));
            assert!(s.lower <= best && best <= s.upper);
        }
    }

    #[test]
    fn the_extended_line() {
        let (m, p) = (Ext::minus(0.5), Ext::plus(0.5));
        assert!(m.le(p) && !p.le(m) && m.le(m) && p.le(Ext::minus(0.6)));
        // a face at 0.5 is inside an upper edge at 0.5^+, not at 0.5^-
        assert!(p.holds_below(0.5) && !m.holds_below(0.5));
        assert!(m.holds_above(0.5) && !p.holds_above(0.5));
        let iv = Interval { lo: m, hi: p };
        assert!(iv.holds(0.5) && !Interval { lo: p, hi: p }.holds(0.5));
        assert_eq!(
            Interval {
                lo: m,
                hi: Ext::plus(0.75)
            }
            .width(),
            0.25
        );
    }
}
