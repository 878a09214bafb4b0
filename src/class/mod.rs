//! What a teacher hands a class and what comes back: seeded variants of one exercise with
//! their sheet, answer key and Moodle quiz ([`variants`], [`sheet`], [`moodle`]), the self-check page
//! of an exercise ([`exercise`]), and the checker of a student's answers ([`check`]).

pub mod catalogue;
pub mod check;
pub mod compare;
pub mod exercise;
pub mod moodle;
pub mod sheet;
pub mod variants;
pub mod vectors;
