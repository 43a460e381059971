<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:24">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="16" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.5" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.015">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="25" y="0" z="2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.05" y="-1" z="0" />
                        <size x="0.05" y="2" z="1." />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawprism mask="1 | 2 | 6 | 7">
                        <point x="19" y="-1" z="1.0" />
                        <point x="9" y="-1" z="0" />
                        <point x="-0.5" y="-1" z="0" />
                        <point x="-0.5" y="-1" z="0" />
                        <point x="19" y="1" z="1.0" />
                        <point x="9" y="1" z="0" />
                        <point x="-0.5" y="1" z="0" />
                        <point x="-0.5" y="1" z="0" />
                    </drawprism>
                    <setmkfluid mk="0" />
                    <fillbox x="0.5" y="0" z="0.05">
                        <modefill>void</modefill>
                        <point x="-1" y="-1" z="-1" />
                        <size x="20" y="2" z="1.66" />
                    </fillbox>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <piston_focused>
                    <mkbound value="10" comment="Mk-Bound of selected particles" />
                    <depth value="0.66" comment="Water depth (default=0)" />
                    <start value="0" comment="Start time (default=0)" />
                    <duration value="0" comment="Movement duration, Zero is the end of simulation (default=0)" />
                    <pistondir x="1" y="0" z="0" comment="Movement direction (default=(1,0,0))" />
                    <spectrum value="jonswap" comment="Spectrum type: jonswap,pierson-moskowitz" />
                    <discretization value="cosstretched" comment="Spectrum discretization: regular,random,stretched,cosstretched (default=regular)" />
                    <randomseed value="2" comment="Random seed to initialize a pseudorandom number generator (only for random discretisation)" />
                    <waveorder value="2" comment="Order wave generation 1:1st order, 2:2nd order (default=1)" />
                    <waveheight value="0.10" comment="Significant Wave Height (Hs)" />
                    <waveperiod value="1.8" comment="Peak Period" />
                    <gainstroke value="1" comment="Gain factor to amplify/reduce the paddle stroke (default=1)" />
                    <peakcoef value="3.3" comment="Peak enhancement coefficient (default=3.3)" />
                    <waves value="64" comment="Number of waves to create focused waves (default=128)" />
                    <xf value="7.5" comment="Focused location" />
                    <fphase value="0" comment="Focused phase [deg] (default=0)" />
                    <maxwaveh nwaves="1000" comment="Number of waves to compute maximum wave H (default=1000)" />
                    <!-- <maxwaveh time="0" comment="Time to compute maximum wave H (default=1000 waves)" /> -->
                    <ramptime value="2" comment="Time for initial ramp generation (default=0)" />
                    <fpretime value="0" comment="Initial extra time for focus generation (default=5)." />
                    <fmovtime value="30" comment="Final time for paddle motion (default=0)" />
                    <fmovramp value="2" comment="Final ramp time before final time motion (default=0)" />
                    <!-- Each <savemotion> line generates a different file with paddle displacement and theoretical elevation and velocity. -->
                    <!-- In <savemotion> when "time" is not defined, it is automatically calculated accoding to simulation time. -->
                    <!-- In <savemotion> when "timedt" is not defined, it is automatically calculated accoding to TimeOut of simulation. -->
                    <savemotion time="30" timedt="0.02" xpos="7.5" zpos="-0.16" comment="Saves motion data. xpos and zpos are optional. zpos=-depth of the measuring point" />
                    <savemotion time="30" timedt="0.02" xpos="6.0" zpos="-0.16" comment="Saves motion data. xpos and zpos are optional. zpos=-depth of the measuring point" />
                </piston_focused>
            </wavepaddles>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="30" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="36645" nb="1707" nbf="1439" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.495" y="0" z="0" />
                    <posmax x="19.005" y="0" z="1.005" />
                </positions>
                <fixed count="1439" id="0-1438" mkcount="1" mkvalues="10" />
                <moving count="268" id="1439-1706" mkcount="1" mkvalues="20" />
                <fluid count="34938" id="1707-36644" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="1439" />
            <moving mkbound="10" mk="20" begin="1439" count="268" refmotion="0" />
            <fluid mkfluid="0" mk="1" begin="1707" count="34938" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.015" units_comment="metres (m)" />
            <h value="0.031819805153" units_comment="metres (m)" />
            <b value="226022.4" units_comment="Pascal (Pa)" />
            <massbound value="0.225" units_comment="kg" />
            <massfluid value="0.225" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseFocusedWaves__Dp.vtk" mk="10,20" mkbound="0,10" />
            <vtkfile name="CaseFocusedWaves__Actual.vtk" mk="10,20" mkbound="0,10" />
        </vtkout>
    </execution>
</case>
