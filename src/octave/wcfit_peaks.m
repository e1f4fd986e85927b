## -*- texinfo -*-
## @deftypefn {} {@var{pk} =} wcfit_peaks (@var{model})
## @deftypefnx {} {@var{pk} =} wcfit_peaks (@var{model}, @var{fmin}, @var{fmax}, @var{df})
## @deftypefnx {} {@var{pk} =} wcfit_peaks (@dots{}, @var{path}, @var{value}, @dots{})
## The refined peak of |T| of every series of the model file @var{model}
## over @var{fmin}..@var{fmax} Hz (default 0.5..15, a grid of step @var{df},
## default 0.01), as @code{wcfit peaks} prints it: a struct array with
## fields name, peak, freq_hz, phase_deg.  Trailing @var{path}, @var{value}
## pairs set parameters first, as @code{--set} does.
## @end deftypefn
function pk = wcfit_peaks (model, varargin)
  range = {0.5, 15, 0.01};
  if (numel (varargin) >= 3 && isnumeric (varargin{1}))
    range = varargin(1:3);
    varargin = varargin(4:end);
  endif
  pk = wcfit_mex ("peaks", model, range{:}, varargin);
endfunction
