#pragma once
// Exit statuses of the etalon command, one list for every verb.
namespace etalon::app {
constexpr int kOk = 0;
constexpr int kCheckFailed = 1;      // a proof, a stale generated file, a tolerance, an identity
constexpr int kBadInput = 2;         // the caller's input; the message names the value
constexpr int kDesignUnstable = 3;   // `design`: only an unstable or marginal loop meets the request
constexpr int kDesignUnattainable = 4;  // `design`: no stable design meets the specifications
constexpr int kToolMissing = 69;     // EX_UNAVAILABLE: `report` without gnuplot on PATH
constexpr int kInternalError = 70;   // EX_SOFTWARE (sysexits.h): a failure of etalon itself
}  // namespace etalon::app
