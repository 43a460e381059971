<!-- Case name: CaseFloating -->
<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:21">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="1" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000.0" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="3" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <_hdp value="2" comment="Alternative option to calculate the smoothing length (h=hdp*dp)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="241" fluidcount="9" />
        <geometry>
            <definition dp="0.2" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-5" y="0" z="-10" />
                <pointmax x="158" y="40" z="10" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual| bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Bathymetry from file XYZ -->
                    <setmkbound mk="0" />
                    <drawbathymetry>
                        <zpoints file="Bathymetry.xyz">
                            <move x="-439998.30" y="-1148505.00" z="0" />
                            <rotate angx="0" angy="0" angz="0" />
                            <scale x="1" y="1" z="1.8" />
                            <selection>
                                <point x="170" y="20" />
                                <size x="110" y="70" />
                            </selection>
                        </zpoints>
                        <grid dp="2">
                            <initdomain>
                                <point x="200" y="30" />
                                <size x="60" y="40" />
                            </initdomain>
                            <expands>
                                <xmin size="10" z="15" size2="8" _z2="15" />
                                <xmax size="20" z="28" _size2="0.1" _z2="24" />
                            </expands>
                            <periodicy rampwidth="4" flatwidth="1" />
                            <finalmove x="-185" y="-30" z="-21" />
                        </grid>
                        <savepoints value="true" comment="Saves VTK with final for debug (default=0)" />
                        <savegrid value="true" comment="Saves VTK with final grid cells for debug (default=0)" />
                    </drawbathymetry>
                    <!-- Increases bathymetry thickness -->
                    <redrawnear targettp="void" bordertp="bound" times="3">
                        <dirfilter>bottom</dirfilter>
                    </redrawnear>
                    <!-- Piston -->
                    <setmkbound mk="10" />
                    <fillbox x="0.5" y="2" z="-2">
                        <modefill>void</modefill>
                        <point x="0" y="-2" z="-10" />
                        <size x="1" y="54" z="16" />
                    </fillbox>
                    <!-- Water -->
                    <setmkfluid mk="0" />
                    <fillbox x="4" y="4" z="-2">
                        <modefill>void</modefill>
                        <point x="0" y="-2" z="-10" />
                        <size x="150" y="54" z="10" />
                    </fillbox>
                    <shapeout file="" />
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
                <piston>
                    <mkbound value="10" comment="Mk-Bound of selected particles" />
                    <waveorder value="2" comment="Order wave generation 1:1st order, 2:2nd order (def=1)" />
                    <start value="0" comment="Start time (def=0)" />
                    <duration value="0" comment="Movement duration, Zero is the end of simulation (def=0)" />
                    <depth value="5.5" comment="Fluid depth (def=0)" />
                    <pistondir x="1" y="0" z="0" comment="Movement direction (def=(1,0,0))" />
                    <waveheight value="1.5" comment="Wave height" />
                    <waveperiod value="4" comment="Wave period" />
                    <gainstroke value="1.1" comment="Gain factor to amplify/reduce the paddle stroke (default=1)" />
                    <phase value="0" comment="Initial wave phase in function of PI (def=0)" />
                    <ramp value="1" comment="Periods of ramp (def=0)" />
                    <savemotion periods="20" periodsteps="20" xpos="6.0" zpos="-0.26" comment="Saves motion data. xpos and zpos are optional. zpos=-depth of the measuring point" />
                </piston>
            </wavepaddles>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="1" comment="Saves particle position using double precision (default=0)" />
            <parameter key="Boundary" value="1" comment="Boundary method 1:DBC, 2:mDBC (default=1)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="3" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="FtIgnoreRadius" value="0" comment="Ignores floating body radius with periodic conditions (default=0)" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="30" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1.0" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <parameter key="WrnPartsOut" value="1" comment="Active warning according to number of out particles (default=1)" />
            <parameter key="YPeriodicIncX" value="0" comment="Increase of X with periodic BC in axis Y" units_comment="metres (m)" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="2620707" nb="468072" nbf="420872" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-3" y="0" z="-10" />
                    <posmax x="95" y="39.8" z="7" />
                </positions>
                <fixed count="420872" id="0-420871" mkcount="1" mkvalues="10" />
                <moving count="47200" id="420872-468071" mkcount="1" mkvalues="20" />
                <fluid count="2152635" id="468072-2620706" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="420872" />
            <moving mkbound="10" mk="20" begin="420872" count="47200" refmotion="0" />
            <fluid mkfluid="0" mk="1" begin="468072" count="2152635" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.2" units_comment="metres (m)" />
            <h value="0.41569219382" units_comment="metres (m)" />
            <b value="5045142.8571" units_comment="Pascal (Pa)" />
            <massbound value="8" units_comment="kg" />
            <massfluid value="8" units_comment="kg" />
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
            <vtkfile name="CaseBathymetryOpen__Actual.vtk" mk="10" mkbound="0" />
        </vtkout>
    </execution>
</case>
