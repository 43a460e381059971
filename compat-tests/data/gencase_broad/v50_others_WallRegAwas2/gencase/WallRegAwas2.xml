<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:09">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" />
            <cflnumber value="0.2" comment="Coefficient to multiply Dt" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (H=coefficient*sqrt(3*dp^2) in 3D)" />
            <gamma value="7" comment="Politropic constant for water used in the state equation" />
            <rhop0 value="1000" comment="Reference density of the fluid" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.006">
                <pointmin x="-1" y="1" z="-1" />
                <pointmax x="5" y="1" z="5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.014" y="0" z="0" />
                        <size x="0.014" y="2" z="0.6" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | right</boxfill>
                        <point x="-0.2" y="0" z="0" />
                        <size x="3.2" y="2" z="0.6" />
                    </drawbox>
                    <_drawpoint x="3" y="1" z="-0.15" />
                    <setmkfluid mk="0" />
                    <fillbox x="0.25" y="1" z="0.05">
                        <modefill>void</modefill>
                        <point x="-1" y="0" z="-1" />
                        <size x="6" y="2" z="1.268" />
                        <_size x="6" y="2" z="1.1" />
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
            <gauges>
                <default>
                    <savevtkpart value="true" comment="Creates VTK files for each PART (default=false)" />
                    <_computedt value="0.001" comment="Time between measurements. 0:all steps (default=TimeOut)" units_comment="s" />
                    <_computetime start="0.1" end="0.2" comment="Start and end of measures. (default=simulation time)" units_comment="s" />
                    <output value="true" comment="Creates CSV files of measurements (default=false)" />
                    <_outputdt value="0" comment="Time between output measurements. 0:all steps (default=TimeOut)" units_comment="s" />
                    <_outputtime start="0" end="10" comment="Start and end of output measures. (default=simulation time)" units_comment="s" />
                </default>
            </gauges>
            <wavepaddles>
                <piston>
                    <mkbound value="10" comment="Mk-Bound of selected particles" />
                    <start value="0" comment="Start time (default=0)" />
                    <duration value="0" comment="Movement duration, Zero is the end of simulation (default=0)" />
                    <depth value="0.266" comment="Water depth (default=0)" />
                    <pistondir x="1" y="0" z="0" comment="Movement direction (default=(1,0,0))" />
                    <waveorder value="1" comment="Order wave generation 1:1st order, 2:2nd order (default=1)" />
                    <waveheight value="0.1" comment="Wave height" />
                    <waveperiod value="1.3" comment="Wave period" />
                    <gainstroke value="1" comment="Gain factor to amplify/reduce the paddle stroke (default=1)" />
                    <phase value="0" comment="Initial wave phase in function of PI (default=0)" />
                    <ramp value="1" comment="Periods of ramp (default=0)" />
                    <_usefiledata file="PistonFile_WallRegLong.csv" swlmod="-0.266916" comment="Uses motion and elevation from file" />
                    <savemotion periods="24" periodsteps="20" xpos="2" zpos="-0.5" comment="Saves motion data. xpos and zpos are optional. zpos=-depth of the measuring point" />
                    <awas_zsurf>
                        <startawas value="2.6" comment="Time to start AWAS correction (default=start+ramp*waveperiod)" />
                        <swl value="0.266" comment="Still water level (free-surface water)" />
                        <_elevation value="2" comment="Order wave to calculate elevation 1:1st order, 2:2nd order (default=2)" />
                        <_gaugex value="0.05" comment="Position in X from piston to measure free-surface water (default=5*Dp)" />
                        <_gaugex valueh="3" comment="Position in X from piston to measure free-surface water (according H value)" />
                        <gaugex valuedp="5" comment="Position in X from piston to measure free-surface water (according Dp value)" />
                        <gaugey value="1" comment="Position in Y to measure free-surface water" />
                        <gaugezmin value="0.1" comment="Minimum position in Z to measure free-surface water, it must be in water (default=domain limits)" />
                        <gaugezmax value="0.4" comment="Maximum position in Z to measure free-surface water (default=domain limits)" />
                        <gaugedp value="0.1" comment="Resolution to measure free-surface water, it uses Dp*gaugedp (default=0.1)" />
                        <_coefmasslimit value="0.4" comment="Coefficient to calculate mass of free-surface (default=0.5 on 3D and 0.4 on 2D)" />
                        <savedata value="1" comment="Saves CSV with information 1:by part, 2:by step (default=0)" />
                        <_limitace value="2" comment="Factor to limit maximum value of acceleration, with 0 disabled (default=2)" />
                        <_correction coefstroke="1.8" coefperiod="1" powerfunc="3" comment="Drift correction configuration (default=no applied)" />
                    </awas_zsurf>
                </piston>
            </wavepaddles>
        </special>
        <parameters>
            <parameter key="PosDouble" value="1" comment="**DEPRECATED** Precision in particle interaction 0:Simple, 1:Double, 2:Uses and save double (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (def=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Eulerian equations (def=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (def=1)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity Formulation 1:Artificial, 2:Laminar+SPS (def=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtemin*h/speedsound (def=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="TimeMax" value="20" comment="Time of simulation" />
            <parameter key="TimeOut" value="0.02" comment="Time between output files" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** Allowed percentage of fluid particles out the domain (def=1)" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (def=700)" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (def=1300)" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="22492" nb="1035" nbf="635" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.202" y="1" z="0.002" />
                    <posmax x="3.002" y="1" z="0.602" />
                </positions>
                <fixed count="635" id="0-634" mkcount="1" mkvalues="10" />
                <moving count="400" id="635-1034" mkcount="1" mkvalues="20" />
                <fluid count="21457" id="1035-22491" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="635" />
            <moving mkbound="10" mk="20" begin="635" count="400" refmotion="0" />
            <fluid mkfluid="0" mk="1" begin="1035" count="21457" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="1" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.006" units_comment="metres (m)" />
            <h value="0.010182337649" units_comment="metres (m)" />
            <b value="141264" units_comment="Pascal (Pa)" />
            <massbound value="0.036" units_comment="kg" />
            <massfluid value="0.036" units_comment="kg" />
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
            <vtkfile name="WallRegAwas2__Actual.vtk" mk="10,20" mkbound="0,10" />
        </vtkout>
    </execution>
</case>
