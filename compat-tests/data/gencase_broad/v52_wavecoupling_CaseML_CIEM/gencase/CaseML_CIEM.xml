<?xml version="1.0" encoding="UTF-8" ?>
<!-- Case name: CaseML_Pistons1D_CIEM -->
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:44">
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
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.04">
                <pointmin x="19" y="1.5" z="-4" />
                <pointmax x="100" y="1.5" z="10" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!--CREATION OF BOUNDARY PARTICLES (MULTI-LAYER PISTON) -->
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="42.90" y="0" z="-2.22" />%Position of the coupling location with SWASH
                        <size x="0.2" y="3.0" z="4.0" />
                    </drawbox>
                    <setdrawmode mode="full" />
                    <!--CREATION OF BOUNDARY PARTICLES (FLAT BOTTOM BEFORE MULTI-LAYER PISTON) -->
                    <setmkbound mk="50" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="30" y="0" z="-2.32" />
                        <size x="14.00" y="3.0" z="0.1" />
                    </drawbox>
                    <!--CREATION OF BOUNDARY PARTICLES (STRUCTURE FROM STL) -->
                    <setmkbound mk="20" />
                    <drawfilevtk file="CIEM_3D.vtk" />
                    <setdrawmode mode="full" />
                    <setmkbound mk="30" />
                    <drawfilevtk file="CIEM_walls.vtk" />
                    <setmkbound mk="40" />
                    <drawfilevtk file="CIEM_beach.vtk" />
                    <!--CREATION OF FLUID PARTICLES (FILLBOX WITH WATER) -->
                    <setmkfluid mk="0" />
                    <fillbox x="55" y="1.5" z="-0.5">
                        <modefill>void</modefill>
                        <point x="-1" y="1" z="-4.0" />
                        <size x="100" y="2" z="4.0" />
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
            <!--MOVEMENT OF MULTI-LAYER PISTON WAVEMAKER FROM EXTERNAL FILE CREATED AFTER SWASH SIMULATION -->
            <mlayerpistons>
                <piston1d>
                    <mkbound value="10" comment="Mk-Bound of selected particles" />
                    <filevelx value="CIEM_SWASH_corr_velx_x09_y00.csv" comment="File name with X velocity" />
                    <incz value="0" comment="Z offset (def=0)" />
                    <timedataini value="16" comment="Time offset (def=0)" />
                    <smooth value="0" comment="Smooth motion level (def=0)" />
                </piston1d>
            </mlayerpistons>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="1" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="1" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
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
            <parameter key="TimeMax" value="80" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 100%" />
            </simulationdomain>
        </parameters>
        <particles np="32161" nb="8483" nbf="7889" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="19" y="1.5" z="-2.96" />
                    <posmax x="86.28" y="1.5" z="1.76" />
                </positions>
                <fixed count="7889" id="0-7888" mkcount="3" mkvalues="30,50,60" />
                <moving count="594" id="7889-8482" mkcount="1" mkvalues="20" />
                <fluid count="23678" id="8483-32160" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="20" mk="30" begin="0" count="3514" />
            <fixed mkbound="40" mk="50" begin="3514" count="3214" />
            <fixed mkbound="50" mk="60" begin="6728" count="1161" />
            <moving mkbound="10" mk="20" begin="7889" count="594" refmotion="0" />
            <fluid mkfluid="0" mk="1" begin="8483" count="23678" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="1.5" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.04" units_comment="metres (m)" />
            <h value="0.067882250994" units_comment="metres (m)" />
            <b value="760583.31429" units_comment="Pascal (Pa)" />
            <massbound value="1.6" units_comment="kg" />
            <massfluid value="1.6" units_comment="kg" />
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
            <vtkfile name="CaseML_CIEM__Dp.vtk" mk="20,30,40,50,60" mkbound="10,20,30,40,50" />
            <vtkfile name="CaseML_CIEM__Actual.vtk" mk="20,30,40,50,60" mkbound="10,20,30,40,50" />
        </vtkout>
    </execution>
</case>
