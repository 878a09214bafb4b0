//! What a teacher hands a class and what comes back: seeded variants of one exercise with
//! their sheet, answer key and Moodle quiz ([`variants`]), and the checker of a student's
//! answers ([`check`]).

pub mod check;
pub mod sheet;
pub mod variants;
