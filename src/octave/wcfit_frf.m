## -*- texinfo -*-
## @deftypefn {} {@var{T} =} wcfit_frf (@var{model}, @var{freq_hz}, @var{series})
## @deftypefnx {} {@var{T} =} wcfit_frf (@dots{}, @var{path}, @var{value}, @dots{})
## The complex transmissibility T of the series named @var{series} (a mass
## over the ground input, or an observable) of the model file @var{model}
## at the frequencies @var{freq_hz} (Hz): a column; abs (T) and
## angle (T) * 180 / pi are what @code{wcfit frf} prints.  Trailing
## @var{path}, @var{value} pairs set parameters first.
## @end deftypefn
function T = wcfit_frf (model, freq_hz, series, varargin)
  T = wcfit_mex ("frf", model, double (freq_hz(:)), series, varargin);
endfunction
