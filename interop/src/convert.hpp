// convert.hpp — Model terms as tsk terms (internal).
#ifndef BICOPTER_INTEROP_CONVERT_HPP
#define BICOPTER_INTEROP_CONVERT_HPP

#include <string>

#include <tsk.hpp>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop::detail {

/// The tsk shape of a shape kind (Constant/Linear are not shapes: Triangle is returned).
tsk::Shape shape_of(TermKind k);
/// The tsk term of a shape term (Constant/Linear are not shapes).
tsk::Term<double> to_tsk(const Term& t);
/// Empty if the engine accepts the term, else why not.
std::string check_term(const Term& t);
/// True for identifiers the rule grammar reserves.
bool is_reserved_word(const std::string& s);

}  // namespace bicopter::interop::detail

#endif  // BICOPTER_INTEROP_CONVERT_HPP
