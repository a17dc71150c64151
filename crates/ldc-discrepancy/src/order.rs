//! The deterministic best-first order shared by every branch and bound of
//! the crate (curve cells, 2D extreme strips and 4D cells, star bounds).

/// Implements `Eq`/`Ord` for a heap node: the largest upper bound first,
/// ties broken by the smaller sequence number (the earliest created), so a
/// `BinaryHeap` pops nodes in an order that depends on neither the thread
/// count nor the heap's internals.
///
/// `best_first_order!(Node, |n| (n.upper, n.id))`: the closure gives the
/// node's upper bound (`f64`, compared by `total_cmp`) and sequence number.
macro_rules! best_first_order {
    ($t:ty, |$s:ident| ($upper:expr, $seq:expr)) => {
        impl PartialEq for $t {
            fn eq(&self, o: &Self) -> bool {
                self.cmp(o).is_eq()
            }
        }
        impl Eq for $t {}
        impl PartialOrd for $t {
            fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
                Some(self.cmp(o))
            }
        }
        impl Ord for $t {
            fn cmp(&self, o: &Self) -> std::cmp::Ordering {
                let key = |$s: &Self| ($upper, $seq);
                let ((ua, sa), (ub, sb)) = (key(self), key(o));
                ua.total_cmp(&ub).then_with(|| sb.cmp(&sa))
            }
        }
    };
}

pub(crate) use best_first_order;
