## -*- texinfo -*-
## @deftypefn {} {[@var{freq_hz}, @var{shapes}] =} wcfit_modes (@var{model})
## @deftypefnx {} {@var{d} =} wcfit_modes (@var{model}, "damped")
## The undamped natural frequencies (Hz, ascending) of the model file
## @var{model} and the mass-normalised shapes (shapes(i, j): mass i in mode
## j); with "damped", the damped modes as a struct array with fields
## natural_hz, damping_ratio, damped_hz.  Trailing @var{path}, @var{value}
## pairs set parameters first.
## @end deftypefn
function [a, b] = wcfit_modes (model, varargin)
  if (numel (varargin) >= 1 && strcmp (varargin{1}, "damped"))
    a = wcfit_mex ("damped", model, varargin(2:end));
  else
    [a, b] = wcfit_mex ("modes", model, varargin);
  endif
endfunction
