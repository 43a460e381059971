<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:24">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="3" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0.8" auto="false" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="30" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.025" units_comment="metres (m)">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-5.05" y="5.0" z="-0.05" />
                <pointmax x="5.05" y="5.0" z="15.05" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-5" y="0" z="0.0" />
                        <size x="10" y="10" z="14" />
                    </drawbox>
                    <setdrawmode mode="face" />
                    <setmkbound mk="20" />
                    <drawbox>
                        <boxfill>bottom</boxfill>
                        <point x="-5" y="0" z="0.0" />
                        <size x="10.0" y="10.0" z="8.5" />
                    </drawbox>
                    <shapeout file="Boundary" />
                    <setdrawmode mode="full" />
                    <setmkbound mk="51" />
                    <drawcylinder radius="1.0" mask="0">
                        <point x="0" y="2" z="14" />
                        <point x="0" y="8" z="14" />
                    </drawcylinder>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <initials>
            <moverandom mkfluid="0" randomseed="0" dpxyz="0.001" />
        </initials>
        <floatings>
            <floating mkbound="51" relativeweight="1.20" />
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="1" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="2" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.000001" comment="Viscosity value" units_comment="m^2/s" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="1.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="6.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <parameter key="XPeriodicIncZ" value="0" comment="Periodic BC in X-Y" units_comment="metres (m)" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 20%" />
            </simulationdomain>
        </parameters>
        <particles np="227509" nb="5578" nbf="401" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-5.00001" y="5" z="0" />
                    <posmax x="5.00001" y="5" z="15" />
                </positions>
                <fixed count="401" id="0-400" mkcount="1" mkvalues="30" />
                <floating count="5177" id="401-5577" mkcount="1" mkvalues="61" />
                <fluid count="221931" id="5578-227508" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="20" mk="30" begin="0" count="401" />
            <floating mkbound="51" mk="61" begin="401" count="5177">
                <massbody value="3882.75" units_comment="kg" />
                <masspart value="0.625" units_comment="kg" />
                <center x="-1.9215e-17" y="5" z="14" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="999.714" v12="0" v13="-1.249e-14" />
                    <values v21="0" v22="1999.43" v23="0" />
                    <values v31="-1.249e-14" v32="0" v33="999.714" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="5578" count="221931" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="5" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.025" units_comment="metres (m)" />
            <h value="0.042426406871" units_comment="metres (m)" />
            <b value="1009028.5714" units_comment="Pascal (Pa)" />
            <massbound value="0.625" units_comment="kg" />
            <massfluid value="0.625" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseFloatingSphereVal2D_Boundary_Dp.vtk" mk="30" mkbound="20" />
            <vtkfile name="CaseFloatingSphereVal2D_Boundary_Actual.vtk" mk="30" mkbound="20" />
            <vtkfile name="CaseFloatingSphereVal2D__Dp.vtk" mk="61" mkbound="51" />
            <vtkfile name="CaseFloatingSphereVal2D__Actual.vtk" mk="61" mkbound="51" />
        </vtkout>
    </execution>
</case>
